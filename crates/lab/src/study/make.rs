//! `mouthsync study make`: one clip per (utterance, condition) through the same face, so the
//! only thing that differs between conditions is how the mouth moves.
//!
//! Every condition is rendered by the same path as `animate` ([`mouthsync_face::animator::Animator`],
//! the first model's mouth synthesiser, the same compositor): a model's clip from its inversion
//! of the real audio, the "Ori" clip from the real mouth's own eigenlip parameters (the tracked
//! crops projected on the first model's basis, mean-normalised as the models' estimates are).
//! Rendering the real mouth through the synthesiser, rather than showing the recording, keeps
//! the rendering's own artefacts in every condition, as the paper's Ori condition does.

use super::{clip_path, Clip, Manifest, Result, SplitMix, StudyError, CLIPS, MANIFEST, ORIGINAL};
use crate::corpus::Corpus;
use mouthsync_data::VISUAL_DIM;
use mouthsync_face::animate::{AnimateOptions, StageTimes};
use mouthsync_face::animator::{Animator, Face};
use mouthsync_face::eigenlip::{upsample_25_to_100, PARAMS_PER_CHANNEL};
use mouthsync_face::input::SoundEnergy;
use mouthsync_face::model::ModelFile;
use mouthsync_lipsync::model::VisualEstimate;
use mouthsync_lipsync::speaker::WarpChoice;
use mouthsync_render::{FaceAssets, Soundtrack, VideoConfig, VideoWriter};
use std::path::{Path, PathBuf};

/// What [`make_study`] needs besides the corpus.
pub struct MakeOptions {
    /// Model files, one synthesised condition each.
    pub models: Vec<PathBuf>,
    /// Face assets (`None`: the bundled GRID s1 face).
    pub face: Option<PathBuf>,
    /// Seed of the clip names.
    pub seed: u64,
    pub warp: WarpChoice,
    /// Strength of the liveliness post-filter on the models' estimates, each with its own
    /// model's statistics (`animate --liveliness`; `None` off). Ori is never filtered.
    pub liveliness: Option<f64>,
    /// Clips keep the camera's grain in the still parts of the picture (`animate
    /// --camera-grain`).
    pub camera_grain: bool,
}

/// Makes a study of every utterance of `corpus` (its ids, e.g. narrowed by an ids file) in
/// `out`: `clips/NAME.mp4` and, written last so an interrupted run leaves no study that looks
/// complete, `manifest.json`. `say` hears progress.
pub fn make_study(
    corpus: &Corpus,
    opts: &MakeOptions,
    out: &Path,
    say: &dyn Fn(&str),
) -> Result<Manifest> {
    if opts.models.is_empty() {
        return Err(StudyError::Invalid(
            "study make: give at least one --models file".into(),
        ));
    }
    if corpus.ids.is_empty() {
        return Err(StudyError::Invalid("study make: no utterances".into()));
    }
    if out.join(MANIFEST).exists() {
        return Err(StudyError::Invalid(format!(
            "{} already holds a study (its manifest.json); choose another directory",
            out.display()
        )));
    }
    let mut models: Vec<(String, ModelFile)> = Vec::new();
    let mut model_paths = Vec::new();
    for p in &opts.models {
        let m = ModelFile::load(p)?;
        let mut name = m.kind().name().to_string();
        // Two models of one system (e.g. two AVAM variants) are told apart by their file names.
        if name == ORIGINAL || models.iter().any(|(n, _)| *n == name) {
            let stem = p
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or("model")
                .to_ascii_lowercase();
            name = format!("{name}-{stem}");
        }
        if models.iter().any(|(n, _)| *n == name) {
            return Err(StudyError::Invalid(format!(
                "study make: {} is given twice",
                p.display()
            )));
        }
        model_paths.push((name.clone(), p.display().to_string()));
        models.push((name, m));
    }
    let face = match &opts.face {
        Some(p) => FaceAssets::load(p)
            .map_err(|e| StudyError::Invalid(format!("face assets {}: {e}", p.display())))?,
        None => FaceAssets::from_bytes(mouthsync_face::bundled::DEFAULT_FACE)
            .map_err(|e| StudyError::Invalid(format!("bundled face assets: {e}")))?,
    };
    let anim = AnimateOptions::default();
    let reference = &models[0].1;
    let animator = Animator::new(
        reference.clone(),
        Face::Composited(Box::new(anim.compositor(&face)?)),
        anim.clone(),
    )?;
    let clips_dir = out.join(CLIPS);
    std::fs::create_dir_all(&clips_dir).map_err(|e| StudyError::io(&clips_dir, e))?;

    let mut conditions = vec![ORIGINAL.to_string()];
    conditions.extend(models.iter().map(|(n, _)| n.clone()));
    let mut rng = SplitMix::new(opts.seed);
    let mut clips = Vec::new();
    for id in &corpus.ids {
        let files = corpus.files(id);
        let audio_path = files
            .audio
            .clone()
            .ok_or_else(|| StudyError::Invalid(format!("{id}: no audio file in the corpus")))?;
        let audio = mouthsync_audio::decode_file(&audio_path).map_err(crate::Error::from)?;
        let a16 = mouthsync_audio::resample(&audio, 16_000).map_err(crate::Error::from)?;
        for condition in &conditions {
            say(&format!("{id}: {condition}"));
            let v100 = if condition == ORIGINAL {
                let (feats, _) = reference.analysis.features(&a16.samples, opts.warp)?;
                real_mouth(reference, &files.video, feats.n_frames())?
            } else {
                let m = &models
                    .iter()
                    .find(|(n, _)| n == condition)
                    .ok_or_else(|| StudyError::Invalid(format!("no model for {condition}")))?
                    .1;
                let (feats, _) = m.analysis.features(&a16.samples, opts.warp)?;
                let mut v = m.analysis.estimate(&feats)?.into_vec();
                if let (Some(strength), Some(gv)) = (opts.liveliness, &m.face.trajectory) {
                    gv.apply(&mut v, strength)?;
                }
                v
            };
            let name = fresh_name(&mut rng, &clips);
            let path = clip_path(out, &name);
            let (w, h) = animator.face().dimensions();
            let cfg = VideoConfig::with_camera_grain(anim.fps, opts.camera_grain);
            let mut sink = VideoWriter::create(
                &path,
                w,
                h,
                &cfg,
                Some(Soundtrack {
                    samples: &audio.samples,
                    sample_rate: audio.sample_rate,
                }),
            )
            .map_err(|e| StudyError::Invalid(format!("{}: {e}", path.display())))?;
            animator.render(
                VisualEstimate::Held(v100),
                &SoundEnergy::of(&audio.samples, audio.sample_rate, anim.fps),
                &mut sink,
                &mut StageTimes::default(),
                &|_, _| {},
            )?;
            clips.push(Clip {
                name,
                utterance: id.clone(),
                condition: condition.clone(),
            });
        }
    }
    equalise_sizes(out, &clips)?;
    let manifest = Manifest {
        format: 1,
        seed: opts.seed,
        conditions,
        models: model_paths,
        clips,
    };
    let json = serde_json::to_string_pretty(&manifest)
        .map_err(|e| StudyError::Invalid(format!("manifest: {e}")))?;
    mouthsync_lipsync::blob::write_atomic(&out.join(MANIFEST), json.as_bytes())?;
    Ok(manifest)
}

/// The real mouth of `video` as 100 Hz visual parameters in `model`'s units: the tracked crops
/// projected on its eigenlips, held to the audio's frame count, mean-normalised as its
/// estimates are (so appearance drift of the recording does not mark the Ori clips).
pub fn real_mouth(model: &ModelFile, video: &Path, n100: usize) -> Result<Vec<f32>> {
    let v = tracked_params(model, video, PARAMS_PER_CHANNEL)?;
    let mut up = upsample_25_to_100(&v, VISUAL_DIM, n100);
    if let Some(g) = &model.visual_mean {
        crate::eval::mean_normalise(&mut up, VISUAL_DIM, g);
    }
    Ok(up)
}

/// The mouth of `video` (a recording or a rendered clip) as the first `per_channel` eigenlip
/// coefficients of each channel per video frame (`3 · per_channel` values a frame): tracked
/// and cropped by `model`'s tracker, projected on its eigenlips.
pub fn tracked_params(model: &ModelFile, video: &Path, per_channel: usize) -> Result<Vec<f32>> {
    let track = crate::prepare::mouth_track(video, &model.face.tracker)?;
    let mut v = Vec::with_capacity(track.n_frames() * 3 * per_channel);
    for k in 0..track.n_frames() {
        let crop = track.crop(k).ok_or_else(|| StudyError::BadFile {
            path: video.to_path_buf(),
            msg: "truncated mouth crops".into(),
        })?;
        v.extend(model.face.eigenlips.project(&crop, per_channel)?);
    }
    Ok(v)
}

/// Pads every clip with a trailing `free` box to one common size ([`super::common_size`]):
/// a real mouth's clip encodes to more bytes than a synthesised one, and a rater sees the
/// sizes in the browser. The size reached.
pub fn equalise_sizes(study_dir: &Path, clips: &[Clip]) -> Result<u64> {
    let paths: Vec<PathBuf> = clips
        .iter()
        .map(|c| clip_path(study_dir, &c.name))
        .collect();
    let mut sizes = Vec::with_capacity(paths.len());
    for p in &paths {
        sizes.push(
            std::fs::metadata(p)
                .map_err(|e| StudyError::io(p, e))?
                .len(),
        );
    }
    let target = super::common_size(&sizes);
    for (p, &size) in paths.iter().zip(&sizes) {
        let pad = super::free_box(target - size).ok_or_else(|| StudyError::BadFile {
            path: p.clone(),
            msg: format!("cannot pad {size} bytes to {target}"),
        })?;
        if pad.is_empty() {
            continue;
        }
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(p)
            .map_err(|e| StudyError::io(p, e))?;
        f.write_all(&pad)
            .and_then(|()| f.sync_all())
            .map_err(|e| StudyError::io(p, e))?;
    }
    Ok(target)
}

/// A name no clip has yet.
fn fresh_name(rng: &mut SplitMix, taken: &[Clip]) -> String {
    const ALPHABET: &[u8] = b"abcdefghijklmnopqrstuvwxyz0123456789";
    loop {
        let name: String = (0..super::NAME_LEN)
            .map(|_| ALPHABET[rng.range(0, ALPHABET.len())] as char)
            .collect();
        if !taken.iter().any(|c| c.name == name) {
            return name;
        }
    }
}
