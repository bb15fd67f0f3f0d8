//! A recording analysed in passes over its spooled samples (what every file longer than
//! `LONG_INPUT_FRAMES` gets) against the same recording analysed whole: the passes exist only
//! to bound memory, so on the AVAM's own phone loop they must give the very same frames, and
//! on recognised phones (each 20 s chunk recognised on its own) nearly the same cues.

mod common;

use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Analysis, Constraint, LipSync, PhoneSource};
use std::path::Path;

/// Recordings joined into one 16 kHz WAV at `path`.
fn joined(files: &[std::path::PathBuf], path: &Path) {
    let mut all = Vec::new();
    for f in files {
        all.extend(mouthsync_audio::load_16k(f).unwrap().samples);
    }
    std::fs::write(path, common::wav_bytes(&all, 16_000)).unwrap();
}

fn analyse(ls: &mut LipSync, path: &Path, long_from: usize) -> Analysis {
    ls.long_input_frames = long_from;
    ls.analyse_file(path, &Constraint::None).unwrap()
}

#[test]
fn passes_over_a_grid_recording_give_the_whole_analysis_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("grid.wav");
    let ids = common::sorted_ids();
    // About 45 s: three chunks of the analysis, overlaps and the warp search's blocks.
    let files: Vec<_> = ids[..15]
        .iter()
        .map(|id| common::grid().join(format!("audio/{id}.flac")))
        .collect();
    joined(&files, &input);
    let mut ls = LipSync::bundled().unwrap();
    let whole = analyse(&mut ls, &input, usize::MAX);
    let passes = analyse(&mut ls, &input, 0);
    assert!(whole.frames.len() > 4_000, "{} frames", whole.frames.len());
    assert_eq!(
        passes.adaptation.map(|a| a.warp),
        whole.adaptation.map(|a| a.warp)
    );
    assert_eq!(passes.duration, whole.duration);
    assert_eq!(passes.frames.len(), whole.frames.len());
    let differ = (0..whole.frames.len())
        .filter(|&t| passes.frames[t] != whole.frames[t])
        .count();
    assert_eq!(differ, 0, "{differ} frames differ");
}

#[test]
fn passes_over_other_voices_recognise_each_chunk_and_keep_the_cues() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("timit.wav");
    let timit = common::shared().join("corpus/timit-dev");
    let mut files: Vec<_> = ["dr1-fvmh0", "dr2-marc0"]
        .iter()
        .flat_map(|s| {
            std::fs::read_dir(timit.join(s))
                .unwrap()
                .map(|e| e.unwrap().path())
                .filter(|p| p.extension().is_some_and(|e| e == "wav"))
                .collect::<Vec<_>>()
        })
        .collect();
    files.sort();
    joined(&files, &input);
    let mut ls = LipSync::bundled().unwrap();
    ls.phone_source = PhoneSource::Recognised;
    let whole = analyse(&mut ls, &input, usize::MAX);
    let passes = analyse(&mut ls, &input, 0);
    assert!(whole.frames.len() > 4_000, "{} frames", whole.frames.len());
    assert_eq!(passes.frames.len(), whole.frames.len());
    let rules = ShapeRules::default();
    let (a, b) = (whole.shapes(&rules), passes.shapes(&rules));
    let same = a.iter().zip(&b).filter(|(x, y)| x == y).count() as f64 / a.len() as f64;
    // Each chunk's own cepstral mean and adaptation move a few phones, and the seams more;
    // each phone's jaw makes the shapes follow them: 0.903 measured (0.929 on the estimate
    // alone).
    eprintln!("shapes agree on {same:.3} of the frames");
    assert!(same > 0.88, "shapes agree on {same:.3} of the frames");
    let set = ShapeSet::default();
    assert!(!passes.cues(&rules, &set).is_empty());
}

#[test]
fn the_spooled_estimate_is_the_whole_estimate() {
    let ids = common::sorted_ids();
    let mut samples = Vec::new();
    // Three chunks: on two threads, a wave of two and a wave of one.
    for id in &ids[..15] {
        let f = common::grid().join(format!("audio/{id}.flac"));
        samples.extend(mouthsync_audio::load_16k(&f).unwrap().samples);
    }
    let model = mouthsync::bundled::default_model().unwrap();
    let warp = mouthsync::speaker::WarpChoice::Auto;
    let (feats, adapt) = model.analysis.features(&samples, warp).unwrap();
    let whole = model.analysis.estimate(&feats).unwrap().into_vec();
    let source: &[f32] = &samples;
    let span = model
        .analysis
        .speaker_norm
        .span_features(&source, warp)
        .unwrap();
    assert_eq!(span.adaptation.warp, adapt.warp);
    assert_eq!(span.n_frames(), feats.n_frames());
    // The features themselves, over a span that crosses chunks.
    assert_eq!(
        span.span(1_990, 2_110).unwrap().data,
        feats.span(1_990, 2_110)
    );
    let spooled = model.analysis.estimate_spooled(&span).unwrap();
    assert!(
        feats.n_frames() > 2_000,
        "more than one chunk: {}",
        feats.n_frames()
    );
    assert_eq!(spooled.read(0, spooled.len()).unwrap(), whole);
}
