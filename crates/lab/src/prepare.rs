//! `mouthsync prepare`: the front-ends over a whole corpus, into a [`FeatureStore`].
//!
//! Stages, each resumable (an entry that exists and reads back is not made again):
//! 1. per utterance, in parallel: audio → 16 kHz → MFCC_0_D_A; video → mouth track and crops;
//!    the word alignment is checked against the lexicon and the audio's length;
//! 2. the eigenlip basis from ~1500 mouth images spread evenly over the training utterances;
//! 3. per utterance: 90 eigenlip parameters per video frame, interpolated to 100 Hz;
//! 4. audio-only monophone HMMs trained by embedded Baum–Welch within the word boundaries,
//!    then Viterbi phone-state labels for every utterance.

use crate::corpus::{is_dev, read_alignment, AlignedWord, Corpus};
use crate::error::{Error, Result};
use crate::labels::{format_labels, StateSpan};
use crate::store::*;
use mouthsync_data::VISUAL_DIM;
use mouthsync_face::eigenlip::{upsample_25_to_100, EigenlipBasis, PARAMS_PER_CHANNEL};
use mouthsync_hmm::align::{AlignUtterance, Aligner, AlignerConfig, WordSegment};
use mouthsync_lipsync::aligner::DialogAligner;
use mouthsync_lipsync::blob;
use mouthsync_lipsync::lexicon::Lexicon;
use mouthsync_lipsync::phones::{N_PHONES, SIL, SP};
use rayon::prelude::*;
use std::path::Path;
use std::sync::Mutex;

/// Settings of `prepare`.
#[derive(Debug, Clone)]
pub struct PrepareConfig {
    /// Mouth images used to fit the eigenlips (the paper's 1500).
    pub eigenlip_images: usize,
    /// Components kept in the stored basis (for the fine-detail refinement).
    pub eigenlip_keep: usize,
    pub tracker: mouthsync_video::MouthTrackerConfig,
    pub aligner: AlignerConfig,
    /// Redo every stage even where its output exists.
    pub force: bool,
}

impl Default for PrepareConfig {
    fn default() -> Self {
        PrepareConfig {
            eigenlip_images: 1500,
            eigenlip_keep: 400,
            tracker: Default::default(),
            aligner: Default::default(),
            force: false,
        }
    }
}

/// What a caller sees of progress: a stage name and counts.
pub trait Progress: Sync {
    fn stage(&self, name: &str, total: usize);
    fn tick(&self);
    fn message(&self, msg: &str);
}

/// A silent [`Progress`].
pub struct NoProgress;
impl Progress for NoProgress {
    fn stage(&self, _: &str, _: usize) {}
    fn tick(&self) {}
    fn message(&self, _: &str) {}
}

/// Tolerance for alignment times past the end of the audio (GRID's last `sil` may overrun).
const END_SLACK_SECS: f64 = 0.1;

/// Computes the MFCC_0_D_A features of an audio file.
pub fn audio_features(path: &Path) -> Result<AudioEntry> {
    let audio = mouthsync_audio::load_16k(path)?;
    let mfcc = mouthsync_audio::mfcc_0_d_a(&audio.samples, &Default::default())?;
    let n_frames = mfcc.n_frames();
    let data: Vec<f32> = (0..n_frames).flat_map(|t| mfcc.row(t).to_vec()).collect();
    let entry = AudioEntry {
        n_frames,
        dim: mfcc.dim,
        data,
        duration: audio.duration_secs(),
    };
    Ok(entry)
}

/// Tracks the mouth through a video file.
pub fn mouth_track(path: &Path, cfg: &mouthsync_video::MouthTrackerConfig) -> Result<MouthEntry> {
    let video = mouthsync_video::decode_mp4(path)?;
    let tracker = mouthsync_video::MouthTracker::new(cfg.clone())?;
    let track = tracker.track(&video.frames)?;
    let (width, height) = track
        .crops
        .first()
        .map(|c| c.dimensions())
        .ok_or_else(|| Error::bad_file(path, "the video has no frames"))?;
    let mut crops = Vec::with_capacity(track.crops.len() * (width * height * 3) as usize);
    for c in &track.crops {
        crops.extend_from_slice(c.as_raw());
    }
    Ok(MouthEntry {
        fps: video.fps,
        width,
        height,
        boxes: track.boxes,
        crops,
    })
}

/// Trains the dialog aligner on a store's training split (its stored raw features and the
/// corpus's word alignments), with or without CMVN.
pub fn train_dialog_aligner(store_dir: &Path, cmvn: bool) -> Result<DialogAligner> {
    let (store, manifest) = FeatureStore::open(store_dir)?;
    let corpus = Corpus::open(&manifest.corpus)?;
    let lexicon = Lexicon::bundled()?;
    let utts: Vec<AlignUtterance> = manifest
        .train
        .par_iter()
        .map(|id| {
            let mut u = align_utterance(&store, &corpus, &lexicon, id)?;
            if cmvn {
                let mut f =
                    mouthsync_audio::Features::from_data(u.dim, std::mem::take(&mut u.features))?;
                mouthsync_audio::cmvn(&mut f);
                u.features = f.data;
            }
            Ok(u)
        })
        .collect::<Result<_>>()?;
    if utts.is_empty() {
        return Err(Error::invalid(
            "the store has no training utterances".into(),
        ));
    }
    let aligner =
        mouthsync_hmm::align::train_aligner(&utts, N_PHONES, &AlignerConfig::default(), &|_| {})?;
    Ok(DialogAligner { cmvn, aligner })
}

/// The aligner's training input for a stored utterance: its raw features and the word
/// segments of its alignment file.
pub fn align_utterance(
    store: &FeatureStore,
    corpus: &Corpus,
    lexicon: &Lexicon,
    id: &str,
) -> Result<AlignUtterance> {
    let audio = store.audio(id)?;
    let files = corpus.files(id);
    let words = read_alignment(&files.align)?;
    let segments = word_segments(
        &words,
        lexicon,
        audio.n_frames,
        audio.duration,
        &files.align,
    )?;
    Ok(AlignUtterance {
        features: audio.data,
        dim: audio.dim,
        segments,
    })
}

/// Checks an alignment against the lexicon and the audio duration, and makes the aligner's
/// word segments (100 Hz frames, contiguous, clipped to the audio).
pub fn word_segments(
    words: &[AlignedWord],
    lexicon: &Lexicon,
    n_frames: usize,
    duration: f64,
    origin: &Path,
) -> Result<Vec<WordSegment>> {
    let last_end = words.last().map_or(0.0, |w| w.end);
    if last_end > duration + END_SLACK_SECS {
        return Err(Error::bad_file(
            origin,
            format!("alignment runs to {last_end:.3} s, past the audio's end at {duration:.3} s"),
        ));
    }
    let mut segs = Vec::with_capacity(words.len());
    for w in words {
        let (s, e) = w.frames();
        let (s, e) = (s.min(n_frames), e.min(n_frames));
        if e <= s {
            continue;
        }
        let pronunciations = if w.is_silence() {
            vec![vec![SIL]]
        } else if w.is_short_pause() {
            vec![vec![SP]]
        } else {
            lexicon
                .pronunciations(&w.word)
                .map_err(|e| Error::bad_file(origin, e.to_string()))?
                .to_vec()
        };
        segs.push(WordSegment {
            start: s,
            end: e,
            pronunciations,
        });
    }
    // Close gaps and cover [0, n_frames): the first segment starts at 0, the last ends at T.
    if let Some(first) = segs.first_mut() {
        first.start = 0;
    }
    for i in 1..segs.len() {
        segs[i].start = segs[i - 1].end;
    }
    if let Some(last) = segs.last_mut() {
        last.end = n_frames;
    }
    segs.retain(|s| s.end > s.start);
    if segs.is_empty() {
        return Err(Error::bad_file(origin, "no word falls inside the audio"));
    }
    Ok(segs)
}

fn exists_ok<T: serde::de::DeserializeOwned + serde::Serialize>(
    path: &Path,
    kind: &str,
    force: bool,
) -> bool {
    !force && path.exists() && blob::load::<T>(path, kind).is_ok()
}

/// Runs all stages over a corpus into `out`.
pub fn prepare(
    corpus: &Corpus,
    out: &Path,
    cfg: &PrepareConfig,
    progress: &dyn Progress,
) -> Result<Manifest> {
    let store = FeatureStore::new(out);
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let lexicon = Lexicon::bundled()?;
    let failed: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());
    let fail = |id: &str, e: &Error| {
        progress.message(&format!("skipping {id}: {e}"));
        failed
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push((id.to_string(), e.to_string()));
    };

    // Stage 1: front-ends.
    progress.stage("front-ends", corpus.ids.len());
    let ok_ids: Vec<String> = corpus
        .ids
        .par_iter()
        .filter_map(|id| {
            let r = (|| -> Result<()> {
                let files = corpus.files(id);
                let audio_path = files.audio.clone().ok_or_else(|| {
                    Error::bad_file(corpus.root.join("audio").join(id), "no audio file")
                })?;
                let words = read_alignment(&files.align)?;
                let ap = store.audio_path(id);
                let audio = if exists_ok::<AudioEntry>(&ap, AUDIO_KIND, cfg.force) {
                    store.audio(id)?
                } else {
                    let a = audio_features(&audio_path)?;
                    blob::save(&ap, AUDIO_KIND, &a)?;
                    a
                };
                word_segments(
                    &words,
                    &lexicon,
                    audio.n_frames,
                    audio.duration,
                    &files.align,
                )?;
                let mp = store.mouth_path(id);
                if !exists_ok::<MouthEntry>(&mp, MOUTH_KIND, cfg.force) {
                    let m = mouth_track(&files.video, &cfg.tracker)?;
                    blob::save(&mp, MOUTH_KIND, &m)?;
                }
                Ok(())
            })();
            progress.tick();
            match r {
                Ok(()) => Some(id.clone()),
                Err(e) => {
                    fail(id, &e);
                    None
                }
            }
        })
        .collect();
    if ok_ids.is_empty() {
        return Err(Error::invalid(
            "no utterance of the corpus could be prepared".into(),
        ));
    }
    let train: Vec<String> = ok_ids
        .iter()
        .filter(|id| !is_dev(&corpus.ids, id))
        .cloned()
        .collect();
    let dev: Vec<String> = ok_ids
        .iter()
        .filter(|id| is_dev(&corpus.ids, id))
        .cloned()
        .collect();

    // Stage 2: eigenlips from mouth images spread evenly over the training utterances.
    let basis_path = store.eigenlips_path();
    let basis: EigenlipBasis = if exists_ok::<EigenlipBasis>(&basis_path, EIGENLIP_KIND, cfg.force)
    {
        store.eigenlips()?
    } else {
        let source = if train.is_empty() { &ok_ids } else { &train };
        progress.stage("eigenlips", 1);
        let images = sample_mouths(&store, source, cfg.eigenlip_images)?;
        let b = EigenlipBasis::fit(&images, cfg.eigenlip_keep)?;
        blob::save(&basis_path, EIGENLIP_KIND, &b)?;
        progress.tick();
        b
    };

    // Stage 3: visual parameters per utterance.
    progress.stage("visual parameters", ok_ids.len());
    let basis_changed = cfg.force;
    ok_ids.par_iter().for_each(|id| {
        let vp = store.visual_path(id);
        let r = (|| -> Result<()> {
            if exists_ok::<VisualEntry>(&vp, VISUAL_KIND, basis_changed) {
                return Ok(());
            }
            let audio = store.audio(id)?;
            let mouth = store.mouth(id)?;
            let mut video_rate = Vec::with_capacity(mouth.n_frames() * VISUAL_DIM);
            for k in 0..mouth.n_frames() {
                let crop = mouth
                    .crop(k)
                    .ok_or_else(|| Error::bad_file(store.mouth_path(id), "truncated crops"))?;
                video_rate.extend(basis.project(&crop, PARAMS_PER_CHANNEL)?);
            }
            let frame_rate = upsample_25_to_100(&video_rate, VISUAL_DIM, audio.n_frames);
            Ok(blob::save(
                &vp,
                VISUAL_KIND,
                &VisualEntry {
                    dim: VISUAL_DIM,
                    video_rate,
                    frame_rate,
                },
            )?)
        })();
        if let Err(e) = r {
            fail(id, &e);
        }
        progress.tick();
    });

    // Stage 4: forced alignment.
    let utts: Vec<(String, AlignUtterance)> = ok_ids
        .par_iter()
        .filter_map(|id| {
            align_utterance(&store, corpus, &lexicon, id)
                .ok()
                .map(|u| (id.clone(), u))
        })
        .collect();
    let aligner_path = store.aligner_path();
    let aligner: Aligner = if exists_ok::<Aligner>(&aligner_path, ALIGNER_KIND, cfg.force) {
        blob::load(&aligner_path, ALIGNER_KIND)?
    } else {
        progress.stage("aligner training", 1);
        let train_utts: Vec<AlignUtterance> = utts.iter().map(|(_, u)| u.clone()).collect();
        let a = mouthsync_hmm::align::train_aligner(&train_utts, N_PHONES, &cfg.aligner, &|p| {
            progress.message(&format!("{p:?}"))
        })?;
        blob::save(&aligner_path, ALIGNER_KIND, &a)?;
        progress.tick();
        a
    };
    progress.stage("alignment", utts.len());
    utts.par_iter().for_each(|(id, u)| {
        let lp = store.labels_path(id);
        let r = (|| -> Result<()> {
            if !cfg.force && lp.exists() && store.labels(id).is_ok() {
                return Ok(());
            }
            let labels = aligner.align(u)?;
            let spans: Vec<StateSpan> = labels
                .iter()
                .map(|l| StateSpan {
                    start: l.start,
                    end: l.end,
                    phone: l.phone,
                    state: l.state,
                })
                .collect();
            Ok(blob::write_atomic(&lp, format_labels(&spans).as_bytes())?)
        })();
        if let Err(e) = r {
            fail(id, &e);
        }
        progress.tick();
    });

    let failed = failed.into_inner().unwrap_or_else(|p| p.into_inner());
    let bad: std::collections::HashSet<&String> = failed.iter().map(|(id, _)| id).collect();
    let keep = |v: &Vec<String>| -> Vec<String> {
        v.iter().filter(|id| !bad.contains(id)).cloned().collect()
    };
    let manifest = Manifest {
        format_version: blob::FORMAT_VERSION,
        corpus: corpus.root.clone(),
        ids: keep(&ok_ids),
        train: keep(&train),
        dev: keep(&dev),
        failed: failed.clone(),
        eigenlip_explained: basis.explained_variance(PARAMS_PER_CHANNEL),
        eigenlip_images: cfg.eigenlip_images,
        mouth_width: basis.width,
        mouth_height: basis.height,
        tracker: cfg.tracker.clone(),
    };
    for (name, ids) in [("train.txt", &manifest.train), ("dev.txt", &manifest.dev)] {
        let mut text = ids.join("\n");
        text.push('\n');
        blob::write_atomic(&out.join(name), text.as_bytes())?;
    }
    store.write_manifest(&manifest)?;
    Ok(manifest)
}

/// About `n` mouth images spread evenly over the frames of the given utterances.
fn sample_mouths(store: &FeatureStore, ids: &[String], n: usize) -> Result<Vec<image::RgbImage>> {
    let per_utt = n.div_ceil(ids.len().max(1)).max(1);
    let picked: Vec<Vec<image::RgbImage>> = ids
        .par_iter()
        .map(|id| -> Result<Vec<image::RgbImage>> {
            let m = store.mouth(id)?;
            let nf = m.n_frames();
            Ok((0..per_utt)
                .filter_map(|j| m.crop((2 * j + 1) * nf / (2 * per_utt)))
                .collect())
        })
        .collect::<Result<_>>()?;
    let mut all: Vec<image::RgbImage> = picked.into_iter().flatten().collect();
    if all.len() > n {
        let step = all.len() as f64 / n as f64;
        all = (0..n)
            .map(|i| all[(i as f64 * step) as usize].clone())
            .collect();
    }
    Ok(all)
}
