//! What users hit with their own recordings (issue 35): other sample rates end to end through
//! the CLI, raw PCM into `stream` at another rate and channel count, and the paper's inversion
//! start through `eval --init global-mean`. Each is checked against an independent
//! expectation: the cues of the same speech at 16 kHz, the stream's own frame count and the
//! offline cues, the documented ordering of the two inversion starts.

mod common;
#[path = "common/silence.rs"]
mod silence;

use mouthsync::lipsync::shapes::Shape;
use mouthsync::lipsync::LipSync;
use silence::{example_clip, frame_shapes, offline_shapes};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

/// The share of frames two shape tracks agree on (over the shorter).
fn agreement(a: &[Shape], b: &[Shape]) -> f64 {
    let n = a.len().min(b.len());
    a.iter().zip(b).filter(|(x, y)| x == y).count() as f64 / n.max(1) as f64
}

/// The frame shapes of a TSV cue file (`time shape` lines) over `duration` seconds.
fn tsv_shapes(tsv: &str, duration: f64) -> Vec<Shape> {
    let starts: Vec<(f64, Shape)> = tsv
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let t: f64 = f.next()?.parse().ok()?;
            let s = f.next()?.chars().next()?;
            Some((t, Shape::from_letter(s)?))
        })
        .collect();
    let cues: Vec<mouthsync::lipsync::shapes::Cue> = starts
        .iter()
        .enumerate()
        .map(|(i, &(start, shape))| mouthsync::lipsync::shapes::Cue {
            start,
            end: starts.get(i + 1).map_or(duration, |n| n.0),
            shape,
        })
        .collect();
    frame_shapes(&cues, duration)
}

#[test]
fn other_sample_rates_give_the_cues_of_the_speech() {
    let clip = example_clip();
    let duration = clip.len() as f64 / 16_000.0;
    let dir = tempfile::tempdir().unwrap();
    let ls = LipSync::bundled().unwrap();
    let reference = offline_shapes(&ls, &clip);
    for rate in [8_000u32, 11_025, 22_050, 44_100] {
        let at_rate = mouthsync_audio::resample_samples(&clip, 16_000, rate).unwrap();
        let path = dir.path().join(format!("speech_{rate}.wav"));
        std::fs::write(&path, mouthsync_audio::wav16_mono(&at_rate, rate)).unwrap();
        let o = bin().arg("cues").arg(&path).output().unwrap();
        assert!(
            o.status.success(),
            "{rate} Hz: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let shapes = tsv_shapes(&String::from_utf8(o.stdout).unwrap(), duration);
        let agree = agreement(&shapes, &reference);
        // Measured: 0.532 at 8 kHz (no band above 4 kHz, where the 16 kHz features see
        // fricatives: the clip falls below the training voice's fit, its phones are
        // recognised and their vowels' jaw shapes the mouth), 0.923 at 11.025 kHz, 1.000 at
        // 22.05 and 44.1 kHz.
        let floor = match rate {
            8_000 => 0.48,
            11_025 => 0.88,
            _ => 0.98,
        };
        assert!(
            agree > floor,
            "{rate} Hz: {agree:.3} of the frames as at 16 kHz"
        );
    }
}

#[test]
fn raw_pcm_at_another_rate_and_channel_count_streams_the_speech() {
    let clip = example_clip();
    let rate = 22_050u32;
    let at_rate = mouthsync_audio::resample_samples(&clip, 16_000, rate).unwrap();
    // Stereo, the right channel at half the left's level: mixed to mono, the speech.
    let mut raw = Vec::with_capacity(at_rate.len() * 4);
    for &x in &at_rate {
        for v in [x, 0.5 * x] {
            raw.extend_from_slice(&((v * 32767.0).round() as i16).to_le_bytes());
        }
    }
    let (ok, lines, err) = common::run_stream(&raw, &["--rate", "22050", "--channels", "2"]);
    assert!(ok, "{err}");
    // A frame every 10 ms of the speech (read at another rate or as one channel, the count
    // would be off by the ratio).
    let duration = clip.len() as f64 / 16_000.0;
    let n = lines.len();
    assert!(
        (n as f64 - duration * 100.0).abs() <= 3.0,
        "{n} frames for {duration:.2} s"
    );
    let shapes: Vec<Shape> = lines
        .iter()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).unwrap();
            Shape::from_letter(v["shape"].as_str().unwrap().chars().next().unwrap()).unwrap()
        })
        .collect();
    let ls = LipSync::bundled().unwrap();
    let offline = offline_shapes(&ls, &clip);
    // Measured 0.723 (the stream's fixed lag against the whole utterance, as at 16 kHz mono).
    let agree = agreement(&shapes, &offline);
    assert!(
        agree > 0.66,
        "{agree:.3} of the frames as offline at 16 kHz"
    );
}

#[test]
fn the_papers_inversion_start_runs_and_is_worse_as_documented() {
    let dir = tempfile::tempdir().unwrap();
    let ids = dir.path().join("ids.txt");
    // Three utterances of the fixed dev split (every 10th sorted id), kept out of training.
    let dev: Vec<String> = common::sorted_ids()
        .into_iter()
        .skip(9)
        .step_by(10)
        .take(3)
        .collect();
    std::fs::write(&ids, dev.join("\n")).unwrap();
    let run = |init: &str, iters: &str| -> String {
        let table = dir.path().join(format!("{init}.md"));
        let o = bin()
            .args(["eval", "--model"])
            .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/models/avam.model"))
            .arg("--corpus")
            .arg(common::grid())
            .arg("--ids")
            .arg(&ids)
            .args(["--init", init, "--max-iters", iters, "--table"])
            .arg(&table)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read_to_string(&table).unwrap()
    };
    let pnme = |table: &str| -> f64 {
        table
            .lines()
            .find_map(|l| l.strip_prefix("| avam | "))
            .and_then(|rest| rest.split('|').next())
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("no avam row in\n{table}"))
    };
    // docs/results.md, "Baum–Welch inversion as the paper runs it": over the 90 dev
    // utterances 4.82 % from the global mean with 8 re-estimations, 4.55 % shipped; on these
    // three 5.24 and 4.89.
    let (paper, shipped) = (
        pnme(&run("global-mean", "8")),
        pnme(&run("audio-only", "0")),
    );
    assert!(
        (3.0..8.0).contains(&paper) && (3.0..8.0).contains(&shipped),
        "{paper} {shipped}"
    );
    assert!(
        paper > shipped + 0.2,
        "global mean {paper} % against audio-only {shipped} %"
    );
}
