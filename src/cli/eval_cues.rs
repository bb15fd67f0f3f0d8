//! `mouthsync eval-cues`: cues scored against the real mouths of a GRID-layout corpus.

use crate::cli::lipsync::ShapeArgs;
use crate::cli::print_stdout;
use anyhow::{bail, Result};
use clap::Args;
use mouthsync::blob;
use std::path::PathBuf;

/// The flags of `eval-cues`.
#[derive(Args, Debug, Clone)]
pub struct EvalCuesArgs {
    /// Corpus in the GRID layout (audio/, video/, align/).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Utterance ids, one a line (default: the corpus's dev split).
    #[arg(long)]
    pub ids: Option<PathBuf>,
    #[command(flatten)]
    pub shape: ShapeArgs,
    /// Per-utterance table (TSV) to write.
    #[arg(long)]
    pub table: Option<PathBuf>,
    /// Give each utterance's words (from its .align file) as dialog text.
    #[arg(long)]
    pub transcripts: bool,
}

/// `mouthsync eval-cues`.
pub fn run(args: &EvalCuesArgs) -> Result<()> {
    let EvalCuesArgs {
        corpus,
        ids,
        shape,
        table,
        transcripts,
    } = args;
    let (ids, table, transcripts) = (ids.as_deref(), table.as_deref(), *transcripts);
    use mouthsync::cue_eval as evaluate;
    let (rules, set) = (shape.rules()?, shape.set()?);
    let mut c = mouthsync::corpus::Corpus::open(corpus)?;
    c = match ids {
        Some(p) => c.with_ids_file(p)?,
        None => {
            let mut sorted = c.ids.clone();
            sorted.sort();
            let dev: Vec<String> = sorted
                .iter()
                .filter(|id| mouthsync::corpus::is_dev(&sorted, id))
                .cloned()
                .collect();
            c.ids = dev;
            c
        }
    };
    if c.ids.is_empty() {
        bail!("no utterances to evaluate");
    }
    let ls = shape.lipsync()?;
    let tracker = shape.model_file()?.face.tracker;
    let t0 = std::time::Instant::now();
    let scores = evaluate::evaluate(&ls, &tracker, &c, &c.ids, &rules, &set, transcripts)?;
    let n = scores.len() as f64;
    let mean = |f: &dyn Fn(&evaluate::CueScore) -> f64| scores.iter().map(f).sum::<f64>() / n;
    print_stdout(&format!(
        "{} utterances ({:.1} s): mean r with the real mouth opening — cues {:.3}, continuous opening {:.3}, loudness {:.3}, loudness-only cues {:.3}, phone-lookup cues {:.3}",
        scores.len(),
        t0.elapsed().as_secs_f64(),
        mean(&|s| s.cues),
        mean(&|s| s.opening),
        mean(&|s| s.loudness),
        mean(&|s| s.loudness_cues),
        mean(&|s| s.phone_cues)
    ))?;
    if let Some(t) = table {
        let mut s =
            String::from("id\tframes\tcues\topening\tloudness\tloudness_cues\tphone_cues\n");
        for x in &scores {
            s.push_str(&format!(
                "{}\t{}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\n",
                x.id,
                x.n_video_frames,
                x.cues,
                x.opening,
                x.loudness,
                x.loudness_cues,
                x.phone_cues
            ));
        }
        blob::write_atomic(t, s.as_bytes())?;
    }
    Ok(())
}
