//! Peak memory of the offline verbs on long input: 20 minutes of speech at 44.1 kHz must
//! stay under [`LIMIT_MB`] of resident memory, and `cues`, `tracks`, `invert` and `animate`
//! (the bundled face and an enrolled one) of an input
//! [`LONGER`] times as long within [`GROWTH`] of their peak on it (2 hours against 20 minutes):
//! memory bounded by the work in flight, not by the length. The peak is the child's own
//! `ru_maxrss`, from `wait4`, so nothing else the test process does counts. The default suite
//! runs it on [`SLICE_MINUTES`] (and twice that), `tools/evaluate.sh` (`MOUTHSYNC_EVAL=full`)
//! on [`MINUTES`].

mod common;

use std::path::Path;
use std::process::Command;

/// Resident memory allowed for any verb, whatever the length of the input.
const LIMIT_MB: f64 = 300.0;
/// Length of the generated input.
const MINUTES: f64 = 20.0;
/// Its length in a slice run: longer than a recording the verbs hold whole
/// (`mouthsync::lipsync::LONG_INPUT_FRAMES`).
const SLICE_MINUTES: f64 = 2.0;
/// The longer input is this many times as long: 2 hours in the full run, 4 minutes in a slice.
const LONGER: (f64, f64) = (2.0, 6.0);
/// The longer input's peak may be this much above the shorter one's.
const GROWTH: f64 = 1.10;
/// Address space allowed for one verb under `prlimit --as` (what `ulimit -v` limits): what a
/// process reserves and never touches counts there, so a library's oversized scratch
/// reservation (960 MiB per thread of faer's matrix product on a VM reporting a huge L3)
/// aborts it.
const ADDRESS_SPACE_BYTES: u64 = 1 << 30;

/// A 16-bit WAV of `MINUTES` of GRID speech (20 utterances repeated, at the corpus' 44.1 kHz),
/// written in pieces: a child's `ru_maxrss` starts from its parent's high-water mark (the
/// forked or shared address space is accounted at `exec`), so this process must stay small.
fn long_input(path: &Path, minutes: f64) {
    use std::io::Write;
    let mut ids: Vec<String> = std::fs::read_to_string(common::grid().join("ids.txt"))
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    ids.truncate(20);
    let mut one = Vec::new();
    let mut rate = 0;
    for id in &ids {
        let a =
            mouthsync_audio::decode_file(&common::grid().join(format!("audio/{id}.flac"))).unwrap();
        rate = a.sample_rate;
        one.extend(a.samples);
    }
    let n = (minutes * 60.0 * f64::from(rate)) as usize;
    let pcm = mouthsync_audio::pcm16(&one);
    // The header of `wav16_mono` for `n` samples, then the repeated PCM.
    let mut header = mouthsync_audio::wav16_mono(&[], rate);
    let data_bytes = (2 * n) as u32;
    header[4..8].copy_from_slice(&(36 + data_bytes).to_le_bytes());
    header[40..44].copy_from_slice(&data_bytes.to_le_bytes());
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    w.write_all(&header).unwrap();
    let mut left = 2 * n;
    while left > 0 {
        let k = left.min(pcm.len());
        w.write_all(&pcm[..k]).unwrap();
        left -= k;
    }
    w.flush().unwrap();
}

#[test]
fn long_input_stays_under_the_memory_limit() {
    let minutes = common::Size::from_env().pick(SLICE_MINUTES, MINUTES);
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("long.wav");
    long_input(&input, minutes);
    let bin = env!("CARGO_BIN_EXE_mouthsync");
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/avam.model");
    let model = model.to_str().unwrap();
    // A face enrolled from another speaker's clip: `animate --face` renders it.
    let face = dir.path().join("s27.face");
    let video = common::shared().join("corpus/grid-faces-dev/video/s27_bbbp8n.mp4");
    let enrolled = Command::new(bin)
        .arg("enrol")
        .arg(&video)
        .arg("-o")
        .arg(&face)
        .output()
        .unwrap();
    assert!(enrolled.status.success(), "{enrolled:?}");
    let face = face.to_str().unwrap();
    // (name, verb, output, further arguments)
    let runs: [(&str, &str, &str, &[&str]); 6] = [
        ("cues", "cues", "c.tsv", &[]),
        ("tracks", "tracks", "t.json", &[]),
        ("features", "features", "f.csv", &[]),
        ("invert", "invert", "v.csv", &["--model", model]),
        ("animate", "animate", "a.mp4", &[]),
        ("animate --face", "animate", "e.mp4", &["--face", face]),
    ];
    let mut report = Vec::new();
    let mut peaks = std::collections::HashMap::new();
    for &(name, verb, out, more) in &runs {
        let limit = LIMIT_MB;
        let mut cmd = Command::new(bin);
        cmd.current_dir(dir.path())
            .arg(verb)
            .arg(&input)
            .args(["-o", out])
            .args(more);
        let (ok, mb, err) = common::run_measured(&mut cmd);
        assert!(ok, "{name} failed: {err}");
        report.push(format!("{name} {mb:.0} MB"));
        peaks.insert(name, mb);
        assert!(
            mb < limit,
            "{name}: peak {mb:.0} MB on {minutes} min (limit {limit} MB)"
        );
    }
    eprintln!("peak memory on {minutes} min: {}", report.join(", "));
    let prlimit = Command::new("prlimit").arg("--version").output();
    if prlimit.is_ok_and(|o| o.status.success()) {
        let mut cmd = Command::new("prlimit");
        cmd.current_dir(dir.path())
            .arg(format!("--as={ADDRESS_SPACE_BYTES}"))
            .arg(bin)
            .arg("cues")
            .arg(&input)
            .args(["-o", "limited.tsv"]);
        let (ok, _, err) = common::run_measured(&mut cmd);
        assert!(
            ok,
            "cues under prlimit --as={ADDRESS_SPACE_BYTES} failed: {err}"
        );
        let read = |name: &str| std::fs::read(dir.path().join(name)).unwrap();
        assert!(
            read("limited.tsv") == read("c.tsv"),
            "same cues under the limit"
        );
    } else {
        eprintln!("prlimit not available: the address-space limit is not checked");
    }
    let tracks = std::fs::read_to_string(dir.path().join("t.json")).unwrap();
    let frames = tracks.matches("\"time\":").count();
    let expected = (minutes * 6000.0) as usize;
    assert!(
        frames.abs_diff(expected) < 5,
        "{frames} frames for {minutes} min"
    );
    drop(tracks);
    // The same verbs on an input several times as long: their peaks must not follow it.
    let times = common::Size::from_env().pick(LONGER.0, LONGER.1);
    let longer = dir.path().join("longer.wav");
    long_input(&longer, minutes * times);
    let mut report = Vec::new();
    for (name, verb, out, more) in runs.iter().filter(|r| r.0 != "features") {
        let shorter = peaks[name];
        let mut cmd = Command::new(bin);
        cmd.current_dir(dir.path())
            .arg(verb)
            .arg(&longer)
            .args(["-o", out])
            .args(*more);
        let (ok, mb, err) = common::run_measured(&mut cmd);
        assert!(ok, "{name} failed on {} min: {err}", minutes * times);
        report.push(format!("{name} {shorter:.0} → {mb:.0} MB"));
        assert!(
            mb <= GROWTH * shorter,
            "{name}: peak {mb:.0} MB on {} min against {shorter:.0} MB on {minutes} min (at most {:.0} %)",
            minutes * times,
            100.0 * (GROWTH - 1.0)
        );
    }
    eprintln!(
        "peak memory on {minutes} min → {} min: {}",
        minutes * times,
        report.join(", ")
    );
}

/// The 3 s example's first touches of memory come in the 2 MB pages the binary asks the kernel
/// for (`cli::allocator`): with 4 kB pages it takes about 11 k page faults, with the huge-page
/// heap about 1.5 k. Skipped where the kernel gives no transparent huge pages on request.
#[test]
fn a_short_line_touches_its_memory_in_huge_pages() {
    let mode =
        std::fs::read_to_string("/sys/kernel/mm/transparent_hugepage/enabled").unwrap_or_default();
    if !(mode.contains("[madvise]") || mode.contains("[always]")) {
        eprintln!(
            "transparent huge pages are off ({}): not checked",
            mode.trim()
        );
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/bbas3a.flac");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_mouthsync"));
    cmd.current_dir(dir.path())
        .arg("animate")
        .arg(&example)
        .args(["-o", "a.mp4"]);
    let (ok, usage, err) = common::run_with_usage(&mut cmd);
    assert!(ok, "animate failed: {err}");
    let faults = usage.ru_minflt + usage.ru_majflt;
    assert!(
        faults < 5_000,
        "{faults} page faults for the 3 s example (about 11 k without huge pages)"
    );
}
