//! `mouthsync build-face`: the face assets (base clip, blink, jaws, surround) from a corpus's
//! videos.

use anyhow::{Context, Result};
use clap::Args;
use mouthsync::{corpus::Corpus, store::FeatureStore};
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `build-face`.
#[derive(Args, Debug, Clone)]
pub struct BuildFaceArgs {
    /// Corpus in the GRID layout whose videos give the face.
    #[arg(long)]
    pub corpus: PathBuf,
    /// Use the training ids of this store (default: every id of the corpus).
    #[arg(long, conflicts_with = "ids")]
    pub store: Option<PathBuf>,
    /// Use the ids listed in this file, one a line (e.g. the training split).
    #[arg(long)]
    pub ids: Option<PathBuf>,
    /// Whole clips in the base face's video texture.
    #[arg(long, default_value_t = 8)]
    pub snippets: usize,
    /// Face assets file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The model whose mouths drive the surround layer (the face around the mouth moving
    /// with it), fitted on every 6th of the clips (default: the bundled model; every model
    /// trained on the same store shares its eigenlips).
    #[arg(long, conflicts_with = "no_surround")]
    pub model: Option<PathBuf>,
    /// Build no surround layer: the jaw patches alone move the chin.
    #[arg(long)]
    pub no_surround: bool,
}

/// Every how many clips one goes into the surround's fit, and at most how many: a few
/// thousand frames fit its 13 unknowns per pixel many times over.
const SURROUND_EVERY: usize = 6;
const SURROUND_CLIPS: usize = 150;

/// `mouthsync build-face`.
pub fn run(args: &BuildFaceArgs) -> Result<()> {
    let opened = Corpus::open(&args.corpus)?;
    let ids = match (&args.store, &args.ids) {
        (Some(s), _) => FeatureStore::open(s)?.1.train,
        (None, Some(f)) => opened.clone().with_ids_file(f)?.ids,
        (None, None) => opened.ids.clone(),
    };
    if args.snippets == 0 {
        anyhow::bail!("--snippets must be at least 1");
    }
    let clips = mouthsync::corpus::face_clips(&opened, &ids)?;
    let t0 = std::time::Instant::now();
    let opts = mouthsync_render::assets::BuildOptions {
        snippets: args.snippets,
        ..Default::default()
    };
    let mut assets =
        mouthsync_render::assets::build_assets(&clips, &opts).context("building face assets")?;
    if !args.no_surround {
        let model = match &args.model {
            Some(p) => mouthsync::model::ModelFile::load(p)?,
            None => mouthsync::bundled::default_model()?,
        };
        let videos: Vec<PathBuf> = ids
            .iter()
            .step_by(SURROUND_EVERY)
            .take(SURROUND_CLIPS)
            .map(|id| opened.files(id).video)
            .collect();
        assets.surround = Some(
            mouthsync::surround::fit_surround(
                &assets,
                &videos,
                &model.face.tracker,
                &model.face.eigenlips,
            )
            .context("fitting the surround layer")?,
        );
    }
    assets.save(&args.output).context("saving face assets")?;
    note!(
        "face assets ({} bytes) written to {} in {:.1} s",
        assets.byte_size(),
        args.output.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
