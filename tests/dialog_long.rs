//! `cues --dialog` on 20 minutes of speech with its transcript: the long-audio alignment
//! (beam, Viterbi in bounded spans) succeeds in bounded memory, and the library's alignment of
//! the whole puts the words where aligning one utterance at a time does. Text that does not
//! fit long audio, wholly or over a few sentences, is set aside for recognition.
//!
//! The default suite aligns [`SLICE_UTTERANCES`] (5 minutes) for the first test,
//! `tools/evaluate.sh` (`MOUTHSYNC_EVAL=full`) [`UTTERANCES`] (20 minutes).

mod common;

use mouthsync::lipsync::transcript::{align_dialog, phone_agreement};
use std::process::Command;

/// GRID utterances joined into the long dialog (about 3 s each): 20 minutes.
const UTTERANCES: usize = 400;
/// In a slice run: 5 minutes, 50 times what the long-audio aligner takes over at.
const SLICE_UTTERANCES: usize = 100;

#[test]
fn twenty_minutes_of_dialog_align_in_bounded_memory() {
    let grid = common::grid();
    let ids = common::sorted_ids();
    let n = common::Size::from_env().pick(SLICE_UTTERANCES, UTTERANCES);
    let ids = &ids[..n];
    let mut samples = Vec::new();
    let mut text = String::new();
    let aligner = mouthsync::bundled::default_aligner().unwrap();
    let lexicon = mouthsync::lexicon::Lexicon::bundled().unwrap();
    let mut alone: Vec<(usize, Vec<(u16, u8)>)> = Vec::new();
    for id in ids {
        let (s, words) = utterance(&grid, id);
        let f = aligner.features(&s, 1.0).unwrap();
        let (states, _) =
            align_dialog(&aligner.aligner, &lexicon, &words, &f.data, f.n_frames()).unwrap();
        alone.push((samples.len() / 160, states));
        text.push_str(&words);
        text.push(' ');
        samples.extend_from_slice(&s);
    }
    let seconds = samples.len() as f64 / 16_000.0;
    assert!(seconds > 2.875 * n as f64, "{seconds} s of {n} utterances");
    let dir = tempfile::tempdir().unwrap();
    let wav = dir.path().join("long.wav");
    std::fs::write(&wav, common::wav_bytes(&samples, 16_000)).unwrap();
    let joined = samples;
    let dialog = dir.path().join("long.txt");
    std::fs::write(&dialog, &text).unwrap();
    let out = dir.path().join("long.json");
    let (ok, peak_mb, err) = common::run_measured(
        Command::new(env!("CARGO_BIN_EXE_mouthsync"))
            .arg("cues")
            .arg(&wav)
            .arg("--dialog")
            .arg(&dialog)
            .args(["-f", "json"])
            .arg("-o")
            .arg(&out),
    );
    assert!(ok, "{err}");
    assert!(!err.contains("does not fit"), "the words said fit: {err}");
    eprintln!("cues --dialog on {seconds:.0} s: peak {peak_mb:.0} MB");
    assert!(peak_mb < 300.0, "peak memory {peak_mb:.0} MB");
    assert!(std::fs::read_to_string(&out).unwrap().contains("mouthCues"));
    // The words go where aligning one utterance at a time puts them: the phone of nearly
    // every frame agrees (95.50 % measured on the 20 minutes, 96.28 % on the slice's 5; CMVN
    // over the whole file differs from per utterance, and boundaries move by a frame or two).
    let aligner = mouthsync::bundled::default_aligner().unwrap();
    let lexicon = mouthsync::lexicon::Lexicon::bundled().unwrap();
    let f = aligner.features(&joined, 1.0).unwrap();
    let (whole, _) =
        align_dialog(&aligner.aligner, &lexicon, &text, &f.data, f.n_frames()).unwrap();
    let (share, _) = phone_agreement(&whole, &alone);
    eprintln!(
        "phone agreement with one utterance at a time: {:.2} %",
        100.0 * share
    );
    assert!(share > 0.945, "phone agreement {share:.4}");
}

/// GRID utterance `id`: its 16 kHz samples and its words.
fn utterance(grid: &std::path::Path, id: &str) -> (Vec<f32>, String) {
    let s = mouthsync_audio::load_16k(&grid.join(format!("audio/{id}.flac")))
        .unwrap()
        .samples;
    let align = std::fs::read_to_string(grid.join(format!("align/{id}.align"))).unwrap();
    let words: Vec<&str> = align
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|w| *w != "sil" && *w != "sp")
        .collect();
    (s, words.join(" "))
}

#[test]
fn text_that_does_not_fit_long_audio_is_recognised_instead() {
    let grid = common::grid();
    let ids = common::sorted_ids();
    // 30 utterances (about 90 s: the long-audio aligner), and the words of 30 others.
    let mut samples = Vec::new();
    let mut said = Vec::new();
    for id in &ids[..30] {
        let (s, words) = utterance(&grid, id);
        samples.extend_from_slice(&s);
        said.push(words);
    }
    let other: Vec<String> = ids[400..430]
        .iter()
        .map(|id| utterance(&grid, id).1)
        .collect();
    assert!(samples.len() / 160 > mouthsync::lipsync::transcript::LONG_DIALOG_FRAMES);
    // Five sentences in the middle (about 15 s) replaced: the whole file's fit hardly moves,
    // the pieces there fit badly.
    let mut partly = said.clone();
    partly[12..17].clone_from_slice(&other[12..17]);
    let dir = tempfile::tempdir().unwrap();
    let wav = dir.path().join("long.wav");
    std::fs::write(&wav, common::wav_bytes(&samples, 16_000)).unwrap();
    let cues = |dialog: Option<&[String]>, name: &str| {
        let out = dir.path().join(format!("{name}.json"));
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_mouthsync"));
        cmd.arg("cues")
            .arg(&wav)
            .args(["-f", "json", "-o"])
            .arg(&out);
        if let Some(words) = dialog {
            let text = dir.path().join(format!("{name}.txt"));
            std::fs::write(&text, words.join(" ")).unwrap();
            cmd.arg("--dialog").arg(&text);
        }
        let run = cmd.output().unwrap();
        let err = String::from_utf8_lossy(&run.stderr).into_owned();
        assert!(run.status.success(), "{name}: {err}");
        eprintln!("{name}: {}", err.trim());
        (std::fs::read_to_string(&out).unwrap(), err)
    };
    let (recognised, _) = cues(None, "none");
    let (right, err) = cues(Some(&said), "right");
    assert!(!err.contains("does not fit"), "the words said fit: {err}");
    assert_ne!(right, recognised, "the right words constrain the cues");
    let (wrong, err) = cues(Some(&other), "wrong");
    assert!(err.contains("does not fit the audio"), "{err}");
    assert_eq!(wrong, recognised, "wrong words are recognised instead");
    let (part, err) = cues(Some(&partly), "partly");
    assert!(
        err.contains("does not fit the audio (from ") && err.contains("recognised instead"),
        "{err}"
    );
    assert_eq!(part, recognised);
}
