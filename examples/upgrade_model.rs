//! Adds what model formats 5 to 7 added to model files trained before `train` computed it, as
//! `train` does, and writes them in the current format (8: the analysis part first). Always the mouth-opening read-out fitted on the file's own candidates (format
//! 6) and the candidates' eigenlip coefficients (format 7); with `--store`, from the same store and training split, the liveliness post-filter's
//! statistics
//! ([`mouthsync::trajectory::GlobalVariance`]: the real visual parameters of the training
//! utterances, mean-normalised as the model's own were) and the candidates' fine detail at the
//! video's resolution ([`mouthsync_render::detail::DetailBank`], from the same candidate
//! mouths, found again and checked pixel for pixel against the file's). Rewrites each file in
//! place, atomically.
//!
//! ```sh
//! cargo run --release --example upgrade_model -- [--store /work/store] models/*.model
//! ```

use anyhow::{bail, Context, Result};
use mouthsync::experiment::{candidate_mouths, fine_detail_bank};
use mouthsync::model::ModelFile;
use mouthsync::store::FeatureStore;
use mouthsync::trajectory::GlobalVariance;
use mouthsync_data::VISUAL_DIM;
use std::path::PathBuf;

fn main() -> Result<()> {
    let mut store_dir: Option<PathBuf> = None;
    let mut models: Vec<PathBuf> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--store" => store_dir = Some(PathBuf::from(args.next().context("--store DIR")?)),
            _ if a.starts_with("--") => bail!("unknown argument {a}"),
            _ => models.push(PathBuf::from(a)),
        }
    }
    let Some(store_dir) = store_dir else {
        for path in &models {
            let mut model = ModelFile::load(path)?;
            model.fill_derived()?;
            model.save(path)?;
            eprintln!(
                "{}: the opening read-out and the candidates' coefficients",
                path.display()
            );
        }
        return Ok(());
    };
    let (store, manifest) = FeatureStore::open(&store_dir)?;
    let utts = mouthsync::dataset::load_utterances(&store, &manifest.train)?;
    for path in &models {
        let mut model = ModelFile::load(path)?;
        if model.train_ids != manifest.train {
            bail!(
                "{}: trained on another split than {}",
                path.display(),
                store_dir.display()
            );
        }
        let visual: Vec<Vec<f32>> = utts
            .iter()
            .map(|u| {
                let mut v = u.visual.clone();
                if let Some(g) = &model.visual_mean {
                    mouthsync::eval::mean_normalise(&mut v, VISUAL_DIM, g);
                }
                v
            })
            .collect();
        let refs: Vec<&[f32]> = visual.iter().map(Vec::as_slice).collect();
        model.face.trajectory = Some(GlobalVariance::fit(&refs, VISUAL_DIM)?);
        let n = model.face.candidates.images().len();
        let (again, sources) = candidate_mouths(&store, &manifest.train, &model.face.eigenlips, n)?;
        if again.pixels != model.face.candidates.pixels {
            bail!(
                "{}: its candidate mouths are not found again from {}",
                path.display(),
                store_dir.display()
            );
        }
        let corpus = mouthsync::corpus::Corpus::open(&manifest.corpus)?;
        let crop = (
            model.face.tracker.crop_width,
            model.face.tracker.crop_height,
        );
        model.face.fine_detail = Some(fine_detail_bank(&corpus, &store, &sources, crop)?);
        model.fill_derived()?;
        model.save(path)?;
        eprintln!(
            "{}: trajectory statistics of {} utterances, fine detail of {n} candidates",
            path.display(),
            refs.len()
        );
    }
    Ok(())
}
