//! Speech in M4A (AAC with the encoder's priming samples and an edit list) lines up with the
//! same speech in a lossless file, and the MP4 `animate` writes says it lasts as long as its
//! soundtrack.
//!
//! `tests/data/bbas3a.m4a` is `examples/bbas3a.flac` (GRID s1, CC BY 4.0) encoded by ffmpeg
//! 5.1's native AAC encoder, which primes with 1024 samples and writes an edit list:
//! `ffmpeg -i examples/bbas3a.flac -c:a aac -b:a 64k -map_metadata -1 -fflags +bitexact
//! -flags:a +bitexact tests/data/bbas3a.m4a`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The lag (in samples, within ±`max`) that best aligns `b` to `a`: `b[i + lag] ≈ a[i]`.
fn best_lag(a: &[f32], b: &[f32], max: i64) -> i64 {
    let score = |lag: i64| -> f64 {
        a.iter()
            .enumerate()
            .filter_map(|(i, &x)| {
                let j = i as i64 + lag;
                (j >= 0 && (j as usize) < b.len()).then(|| f64::from(x) * f64::from(b[j as usize]))
            })
            .sum()
    };
    (-max..=max)
        .max_by(|&x, &y| score(x).total_cmp(&score(y)))
        .unwrap()
}

#[test]
fn m4a_priming_is_trimmed_so_the_samples_line_up() {
    let flac = mouthsync_audio::load_16k(&repo("examples/bbas3a.flac")).unwrap();
    let m4a = mouthsync_audio::load_16k(&repo("tests/data/bbas3a.m4a")).unwrap();
    // Within 100 ms either way; the priming alone is 1024 samples at 44.1 kHz (23 ms).
    let lag = best_lag(&flac.samples, &m4a.samples, 1600);
    eprintln!(
        "M4A vs FLAC: lag {lag} samples at 16 kHz; {} vs {} samples",
        m4a.samples.len(),
        flac.samples.len()
    );
    assert!(
        lag.abs() <= 16,
        "M4A is {lag} samples off the FLAC (> 1 ms)"
    );
    // The edit list's length is the recording's: no padding at the end either.
    let d = m4a.samples.len() as i64 - flac.samples.len() as i64;
    assert!(d.abs() <= 16, "M4A is {d} samples longer than the FLAC");
}

/// The cues of `audio`, with the inhale shapes kept (`--breaths`): whether a quiet frame counts
/// as silence depends on the recording's noise floor, which AAC's coding noise moves, and that
/// rule is not what this file tests: the decoder's timing is.
fn cues(audio: &Path) -> Vec<(f64, String)> {
    let o = Command::new(env!("CARGO_BIN_EXE_mouthsync"))
        .arg("cues")
        .arg("--breaths")
        .arg(audio)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let (t, s) = l.split_once('\t').unwrap();
            (t.parse().unwrap(), s.to_string())
        })
        .collect()
}

#[test]
fn m4a_cues_are_the_lossless_files_within_a_frame() {
    let a = cues(&repo("examples/bbas3a.flac"));
    let b = cues(&repo("tests/data/bbas3a.m4a"));
    eprintln!("FLAC {a:?}\nM4A  {b:?}");
    // The cues open the same way (no spurious first shape from the decoder's pre-roll), the
    // first sound at the same time up to where coding noise puts a slow opening across the
    // shape threshold ...
    let shapes = |c: &[(f64, String)]| c.iter().take(3).map(|x| x.1.clone()).collect::<Vec<_>>();
    assert_eq!(shapes(&a), shapes(&b), "first cues");
    assert!(
        (a[1].0 - b[1].0).abs() <= 0.02 + 1e-9,
        "first sound at {} (FLAC) vs {} (M4A)",
        a[1].0,
        b[1].0
    );
    // ... and cue by cue the boundaries that both files have agree within one 10 ms frame:
    // the median offset over matching cues.
    let mut offsets: Vec<f64> = a
        .iter()
        .filter_map(|(t, s)| {
            b.iter()
                .filter(|(u, r)| r == s && (u - t).abs() < 0.05)
                .map(|(u, _)| u - t)
                .min_by(|x, y| x.abs().total_cmp(&y.abs()))
        })
        .collect();
    assert!(
        offsets.len() * 10 >= a.len() * 7,
        "{} of {} cues match",
        offsets.len(),
        a.len()
    );
    offsets.sort_by(f64::total_cmp);
    let median = offsets[offsets.len() / 2];
    eprintln!(
        "median cue offset M4A − FLAC: {median:+.3} s over {} cues",
        offsets.len()
    );
    assert!(median.abs() <= 0.01 + 1e-9, "median offset {median} s");
}

/// The boxes directly inside `data`: (type, payload).
fn children(data: &[u8]) -> Vec<(String, &[u8])> {
    let mut out = Vec::new();
    let mut at = 0;
    while at + 8 <= data.len() {
        let size = u32::from_be_bytes(data[at..at + 4].try_into().unwrap()) as usize;
        assert!(size >= 8 && at + size <= data.len(), "box size {size}");
        let kind = String::from_utf8_lossy(&data[at + 4..at + 8]).into_owned();
        out.push((kind, &data[at + 8..at + size]));
        at += size;
    }
    out
}

fn find<'a>(data: &'a [u8], kind: &str) -> Vec<&'a [u8]> {
    children(data)
        .into_iter()
        .filter(|(k, _)| k == kind)
        .map(|(_, p)| p)
        .collect()
}

/// (timescale, duration) of a version-0 `mvhd`/`mdhd`, duration of a version-0 `tkhd`.
fn scale_and_duration(full: &[u8]) -> (u32, u32) {
    assert_eq!(full[0], 0, "version 0");
    let be = |i: usize| u32::from_be_bytes(full[i..i + 4].try_into().unwrap());
    (be(12), be(16))
}

#[test]
fn the_mp4_we_write_lasts_as_long_as_its_soundtrack() {
    use mouthsync_render::{FrameSink, Soundtrack, VideoConfig, VideoWriter};
    let dir = tempfile::tempdir().unwrap();
    // Lengths whose AAC track (whole 1024-sample units) runs past the video's frames.
    for (secs, rate) in [(1.97, 44_100u32), (2.0, 16_000), (0.3, 48_000)] {
        let path = dir.path().join(format!("t{secs}-{rate}.mp4"));
        let n = (secs * f64::from(rate)) as usize;
        let audio: Vec<f32> = (0..n).map(|i| 0.2 * (i as f32 * 0.05).sin()).collect();
        let mut w = VideoWriter::create(
            &path,
            64,
            48,
            &VideoConfig::default(),
            Some(Soundtrack {
                samples: &audio,
                sample_rate: rate,
            }),
        )
        .unwrap();
        let frames = w.target_frames().unwrap();
        for k in 0..frames {
            w.push(&image::RgbImage::from_pixel(
                64,
                48,
                image::Rgb([k as u8, 90, 120]),
            ))
            .unwrap();
        }
        FrameSink::finish(&mut w).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let moov = find(&bytes, "moov")[0];
        let (movie_scale, movie_dur) = scale_and_duration(find(moov, "mvhd")[0]);
        let movie_secs = f64::from(movie_dur) / f64::from(movie_scale);
        let mut audio_secs = None;
        for trak in find(moov, "trak") {
            let tkhd = find(trak, "tkhd")[0];
            let tk_secs = f64::from(u32::from_be_bytes(tkhd[20..24].try_into().unwrap()))
                / f64::from(movie_scale);
            let mdia = find(trak, "mdia")[0];
            let (media_scale, media_dur) = scale_and_duration(find(mdia, "mdhd")[0]);
            let media_secs = f64::from(media_dur) / f64::from(media_scale);
            let handler = String::from_utf8_lossy(&find(mdia, "hdlr")[0][8..12]).into_owned();
            eprintln!("{secs} s at {rate} Hz: {handler} track {media_secs:.4} s (tkhd {tk_secs:.4}), movie {movie_secs:.4} s");
            assert!(
                tk_secs + 1e-3 >= media_secs,
                "{handler}: tkhd {tk_secs} < media {media_secs}"
            );
            assert!(
                movie_secs + 1e-3 >= tk_secs,
                "movie {movie_secs} s < {handler} track {tk_secs} s"
            );
            if handler == "soun" {
                audio_secs = Some(media_secs);
            }
        }
        let audio_secs = audio_secs.expect("an audio track");
        assert!(
            audio_secs + 1e-3 >= secs,
            "the soundtrack covers the speech"
        );
    }
}
