//! The second half of rebuilding `assets/lipmap.bin` (`tools/make_lipmap.sh`): the face mesh
//! tracked on the GRID s1 videos that `examples/enrol_params.rs` (in the workspace root) wrote
//! the model's parameters of, every landmark put in head units, and the lip map fitted from the
//! real parameters to them; then checked on the held-out utterances with the parameters the
//! model estimates from their speech.
//!
//! ```sh
//! cargo run --release -p mouthsync-enrol --example fit_lipmap -- \
//!     ../shared/corpus/grid-s1 TRAIN.tsv DEV.tsv OUT.bin
//! ```

use mouthsync_enrol::geometry::HeadFrame;
use mouthsync_enrol::LipMap;
use mouthsync_facemesh::FaceMesh;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const DIM: usize = 90;

/// One frame: silence, real parameters, estimated ones.
struct Row {
    sil: bool,
    real: Vec<f32>,
    est: Vec<f32>,
}

fn read_rows(path: &Path) -> Result<BTreeMap<String, Vec<Row>>, Box<dyn std::error::Error>> {
    let mut out: BTreeMap<String, Vec<Row>> = BTreeMap::new();
    for line in std::fs::read_to_string(path)?.lines() {
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() != 3 + 2 * DIM {
            return Err(format!("{}: a row of {} fields", path.display(), f.len()).into());
        }
        let v: Vec<f32> = f[3..].iter().map(|s| s.parse()).collect::<Result<_, _>>()?;
        out.entry(f[0].to_string()).or_default().push(Row {
            sil: f[2] == "1",
            real: v[..DIM].to_vec(),
            est: v[DIM..].to_vec(),
        });
    }
    Ok(out)
}

type Error = Box<dyn std::error::Error + Send + Sync>;

/// Per utterance, per frame: the landmarks in head units (x0, y0, …), `None` where lost.
type Tracked = BTreeMap<String, Vec<Option<Vec<f32>>>>;

/// Per frame of every utterance: the landmarks in head units (x0, y0, …) or `None` where lost.
fn landmarks(corpus: &Path, ids: &[String], mesh: &FaceMesh) -> Result<Tracked, Error> {
    let all: Vec<(String, Vec<Option<Vec<f32>>>)> = ids
        .par_iter()
        .map(|id| {
            let v = mouthsync_video::decode_mp4(&corpus.join(format!("video/{id}.mp4")))?;
            let track = mesh.track(&v.frames)?;
            let rows = track
                .iter()
                .map(|f| {
                    let p: Vec<[f32; 2]> = f
                        .landmarks
                        .as_ref()?
                        .points
                        .iter()
                        .map(|q| [q[0], q[1]])
                        .collect();
                    let h = HeadFrame::of(&p)?;
                    Some(p.iter().flat_map(|&q| h.to_head(q)).collect())
                })
                .collect();
            Ok::<_, Error>((id.clone(), rows))
        })
        .collect::<Result<_, _>>()?;
    Ok(all.into_iter().collect())
}

/// The frames of `rows` whose face was found, with their landmarks.
fn pairs<'a>(rows: &'a BTreeMap<String, Vec<Row>>, lms: &Tracked) -> Vec<(&'a Row, Vec<f32>)> {
    let mut v = Vec::new();
    for (id, r) in rows {
        for (row, lm) in r.iter().zip(&lms[id]) {
            if let Some(lm) = lm {
                v.push((row, lm.clone()));
            }
        }
    }
    v
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

fn std(a: &[f64]) -> f64 {
    let n = a.len() as f64;
    let m = a.iter().sum::<f64>() / n;
    (a.iter().map(|x| (x - m).powi(2)).sum::<f64>() / n).sqrt()
}

/// The inner lips' vertical distance (13 → 14) in head units, from a row of landmarks or of
/// displacements.
fn opening(row: &[f32]) -> f64 {
    f64::from(row[2 * 14 + 1] - row[2 * 13 + 1])
}

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [corpus, train, dev, out] = &args[..] else {
        return Err("CORPUS TRAIN.tsv DEV.tsv OUT.bin".into());
    };
    let corpus = PathBuf::from(corpus);
    let (train, dev) = (
        read_rows(Path::new(train)).map_err(|e| e.to_string())?,
        read_rows(Path::new(dev)).map_err(|e| e.to_string())?,
    );
    let mesh = FaceMesh::load_bundled()?;
    let t = std::time::Instant::now();
    let train_ids: Vec<String> = train.keys().cloned().collect();
    let dev_ids: Vec<String> = dev.keys().cloned().collect();
    let lm_train = landmarks(&corpus, &train_ids, &mesh)?;
    let lm_dev = landmarks(&corpus, &dev_ids, &mesh)?;
    eprintln!("mesh tracked in {:.1} s", t.elapsed().as_secs_f64());
    let tr = pairs(&train, &lm_train);
    let dv = pairs(&dev, &lm_dev);
    let mean_est = |rows: &[&Row]| -> Vec<f32> {
        (0..DIM)
            .map(|j| rows.iter().map(|r| r.est[j]).sum::<f32>() / rows.len() as f32)
            .collect()
    };
    let silent: Vec<&Row> = tr.iter().map(|(r, _)| *r).filter(|r| r.sil).collect();
    let rest = mean_est(&silent);
    let provenance = format!(
        "ridge fit of the face mesh's landmarks (head units) on the bundled AVAM's real visual \
         parameters over {} frames of {} GRID s1 training utterances (CC BY 4.0); rest = the mean \
         estimate over their {} silent frames; tools/make_lipmap.sh",
        tr.len(),
        train_ids.len(),
        silent.len()
    );
    let xs: Vec<Vec<f32>> = tr.iter().map(|(r, _)| r.real.clone()).collect();
    let ys: Vec<Vec<f32>> = tr.iter().map(|(_, l)| l.clone()).collect();
    let mut best: Option<(f64, LipMap)> = None;
    for ridge in [1e-3, 1e-2, 1e-1] {
        let mut map = LipMap::fit(&xs, &ys, rest.clone(), ridge, provenance.clone())?;
        // The gain that gives the estimate's openings the real openings' spread (training).
        let pred_tr: Vec<f64> = tr
            .iter()
            .map(|(r, _)| opening(&map.displacement(&r.est).unwrap().concat()))
            .collect();
        let real_tr: Vec<f64> = tr.iter().map(|(_, l)| opening(l)).collect();
        map.gain = (std(&real_tr) / std(&pred_tr).max(1e-9)) as f32;
        let pred_real: Vec<f64> = dv
            .iter()
            .map(|(r, _)| opening(&map.displacement(&r.real).unwrap().concat()))
            .collect();
        let pred_est: Vec<f64> = dv
            .iter()
            .map(|(r, _)| opening(&map.displacement(&r.est).unwrap().concat()))
            .collect();
        let real_dv: Vec<f64> = dv.iter().map(|(_, l)| opening(l)).collect();
        let (r_real, r_est) = (pearson(&pred_real, &real_dv), pearson(&pred_est, &real_dv));
        println!(
            "ridge {ridge:e}: gain {:.3}; dev {} frames: opening r (from real parameters) {:.3}, (from the estimate) {:.3}",
            map.gain,
            dv.len(),
            r_real,
            r_est
        );
        if best.as_ref().is_none_or(|(b, _)| r_est > *b) {
            best = Some((r_est, map));
        }
    }
    let (_, map) = best.ok_or("no fit")?;
    std::fs::write(out, map.to_bytes()?)?;
    println!("wrote {out} (gain {:.3})", map.gain);
    Ok(())
}
