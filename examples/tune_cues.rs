//! Tunes the shape decision of `mouthsync cues` on *training* utterances (never the dev split):
//! analyses them once, measures the real mouth opening on their videos, then scores settings
//! of [`ShapeRules`] by the mean correlation of the cues' openness with the real opening.
//!
//! ```sh
//! cargo run --release --example tune_cues -- ../shared/corpus/grid-s1 /work/store/train.txt 6
//! ```
//! (corpus, id list, take every Nth id; `MODEL=FILE` for another AVAM than the bundled one).

use mouthsync::corpus::Corpus;
use mouthsync::cue_eval::{real_opening, score};
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Analysis, Constraint, LipSync};
use rayon::prelude::*;
use std::path::PathBuf;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let corpus = PathBuf::from(args.get(1).map_or("../shared/corpus/grid-s1", |s| s));
    let ids_file = PathBuf::from(args.get(2).map_or("/work/store/train.txt", |s| s));
    let every: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(6);
    let c = Corpus::open(&corpus)?.with_ids_file(&ids_file)?;
    let ids: Vec<String> = c.ids.iter().step_by(every.max(1)).cloned().collect();
    // The bundled AVAM, or the model file in $MODEL.
    let ls = match std::env::var("MODEL") {
        Ok(m) => {
            LipSync::new(mouthsync::model::ModelFile::load(std::path::Path::new(&m))?.analysis)?
        }
        Err(_) => LipSync::bundled()?,
    };
    let tracker = mouthsync::bundled::default_model()?.face.tracker;
    let t0 = std::time::Instant::now();
    let data: Vec<(String, Analysis, Vec<f64>, f64)> = ids
        .par_iter()
        .filter_map(|id| {
            let f = c.files(id);
            let a = ls.analyse_file(f.audio.as_ref()?, &Constraint::None).ok()?;
            let (real, fps) = real_opening(&tracker, &f.video).ok()?;
            Some((id.clone(), a, real, fps))
        })
        .collect();
    eprintln!(
        "{} utterances analysed in {:.1} s",
        data.len(),
        t0.elapsed().as_secs_f64()
    );
    // Reference: the opening read out of another model's estimate (e.g. the AVTM), and shifts.
    if let Ok(path) = std::env::var("REF_MODEL") {
        let m = mouthsync::model::ModelFile::load(std::path::Path::new(&path))?;
        let rs: Vec<f64> = data
            .par_iter()
            .map(|(id, a, real, fps)| {
                let f = c.files(id);
                let au = mouthsync_audio::load_16k(f.audio.as_ref().unwrap()).unwrap();
                let (feats, _) = m.analysis.features(&au.samples, ls.warp).unwrap();
                let v = m.analysis.estimate(&feats).unwrap().into_vec();
                let o: Vec<f64> = v
                    .chunks_exact(90)
                    .map(|p| f64::from(ls.openness().opening(p)))
                    .collect();
                let _ = a;
                let per = mouthsync::cue_eval::per_video_frame(&o, real.len(), *fps);
                mouthsync::cue_eval::pearson(&per, real)
            })
            .collect();
        println!(
            "{path}: continuous opening r = {:.4}",
            rs.iter().sum::<f64>() / rs.len() as f64
        );
    }
    for shift in [-4i64, -2, 0, 2, 4, 6] {
        let rs: Vec<f64> = data
            .iter()
            .map(|(_, a, real, fps)| {
                let o: Vec<f64> = (0..a.frames.len() as i64)
                    .map(|t| {
                        let u = (t + shift).clamp(0, a.frames.len() as i64 - 1) as usize;
                        f64::from(a.frames[u].opening)
                    })
                    .collect();
                let per = mouthsync::cue_eval::per_video_frame(&o, real.len(), *fps);
                mouthsync::cue_eval::pearson(&per, real)
            })
            .collect();
        println!(
            "opening shifted {shift:+} frames: r = {:.4}",
            rs.iter().sum::<f64>() / rs.len() as f64
        );
    }
    // A learned read-out: per video frame, features from the analysis → real opening; fitted
    // on the even utterances, scored on the odd ones.
    {
        use mouthsync::cue_eval::{pearson, per_video_frame};
        let feats = |a: &Analysis, n: usize, fps: f64| -> Vec<Vec<f64>> {
            let max_l = a
                .frames
                .iter()
                .map(|f| f.loudness_db)
                .fold(-100.0f32, f32::max);
            let mut cols: Vec<Vec<f64>> = Vec::new();
            for shift in [-4i64, -2, 0, 2, 4] {
                let o: Vec<f64> = (0..a.frames.len() as i64)
                    .map(|t| {
                        f64::from(
                            a.frames[(t + shift).clamp(0, a.frames.len() as i64 - 1) as usize]
                                .opening,
                        )
                    })
                    .collect();
                cols.push(per_video_frame(&o, n, fps));
            }
            for k in 0..18 {
                let o: Vec<f64> = a
                    .frames
                    .iter()
                    .map(|f| f64::from(f.articulators[k]))
                    .collect();
                cols.push(per_video_frame(&o, n, fps));
            }
            let o: Vec<f64> = a
                .frames
                .iter()
                .map(|f| f64::from(f.evidence.silence))
                .collect();
            cols.push(per_video_frame(&o, n, fps));
            let o: Vec<f64> = a
                .frames
                .iter()
                .map(|f| f64::from((f.loudness_db - max_l).max(-60.0)) / 60.0)
                .collect();
            cols.push(per_video_frame(&o, n, fps));
            (0..n)
                .map(|i| {
                    let mut r: Vec<f64> = cols.iter().map(|c| c[i]).collect();
                    r.push(1.0);
                    r
                })
                .collect()
        };
        let d = 5 + 18 + 2 + 1;
        let mut xtx = vec![0.0f64; d * d];
        let mut xty = vec![0.0f64; d];
        for (i, (_, a, real, fps)) in data.iter().enumerate() {
            if i % 2 == 1 {
                continue;
            }
            for (x, &y) in feats(a, real.len(), *fps).iter().zip(real) {
                for p in 0..d {
                    xty[p] += x[p] * y;
                    for q in 0..d {
                        xtx[p * d + q] += x[p] * x[q];
                    }
                }
            }
        }
        for p in 0..d {
            xtx[p * d + p] += 1.0;
        }
        let m = faer::Mat::from_fn(d, d, |i, j| xtx[i * d + j]);
        let b = faer::Mat::from_fn(d, 1, |i, _| xty[i]);
        use faer::linalg::solvers::Solve;
        let w = m.llt(faer::Side::Lower).unwrap().solve(&b);
        let (mut r_head, mut r_base, mut k) = (0.0, 0.0, 0.0);
        for (i, (_, a, real, fps)) in data.iter().enumerate() {
            if i % 2 == 0 {
                continue;
            }
            let x = feats(a, real.len(), *fps);
            let pred: Vec<f64> = x
                .iter()
                .map(|r| (0..d).map(|p| r[p] * w[(p, 0)]).sum())
                .collect();
            r_head += pearson(&pred, real);
            r_base += pearson(&x.iter().map(|r| r[2]).collect::<Vec<_>>(), real);
            k += 1.0;
        }
        println!(
            "learned read-out (held-out half): r = {:.4} vs opening alone {:.4}",
            r_head / k,
            r_base / k
        );
    }
    let set = ShapeSet::default();
    let eval = |rules: &ShapeRules, tweak: &dyn Fn(&mut Analysis)| -> (f64, f64) {
        let s: Vec<(f64, f64)> = data
            .iter()
            .map(|(id, a, real, fps)| {
                let mut a = a.clone();
                tweak(&mut a);
                let sc = score(id, &a, real, *fps, rules, &set);
                (sc.cues, sc.opening)
            })
            .collect();
        let n = s.len() as f64;
        (
            s.iter().map(|x| x.0).sum::<f64>() / n,
            s.iter().map(|x| x.1).sum::<f64>() / n,
        )
    };
    let base = ShapeRules::default();
    let none = |_: &mut Analysis| {};
    let (r, ro) = eval(&base, &none);
    println!("default rules: cues r = {r:.4} (continuous opening {ro:.4})");
    // Which articulatory override costs or helps.
    type Tweak = Box<dyn Fn(&mut Analysis)>;
    let drops: Vec<(&str, Tweak)> = vec![
        (
            "no silence→X",
            Box::new(|a: &mut Analysis| a.frames.iter_mut().for_each(|f| f.evidence.silence = 0.0)),
        ),
        (
            "no lips-closed→A",
            Box::new(|a: &mut Analysis| {
                a.frames
                    .iter_mut()
                    .for_each(|f| f.evidence.lips_closed = 0.0)
            }),
        ),
        (
            "no G",
            Box::new(|a: &mut Analysis| {
                a.frames
                    .iter_mut()
                    .for_each(|f| f.evidence.labiodental = 0.0)
            }),
        ),
        (
            "no H",
            Box::new(|a: &mut Analysis| a.frames.iter_mut().for_each(|f| f.evidence.lateral = 0.0)),
        ),
        (
            "no rounded",
            Box::new(|a: &mut Analysis| a.frames.iter_mut().for_each(|f| f.evidence.rounded = 0.0)),
        ),
        (
            "no slight",
            Box::new(|a: &mut Analysis| {
                a.frames
                    .iter_mut()
                    .for_each(|f| f.evidence.slightly_rounded = 0.0)
            }),
        ),
    ];
    for (name, t) in &drops {
        println!("{name:>18}: {:.4}", eval(&base, t.as_ref()).0);
    }
    let drops_again = drops;
    // Grid over the opening thresholds and the hold.
    let mut best = (r, base);
    for open_c in [0.2f32, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55] {
        for open_d in [0.55f32, 0.65, 0.75, 0.85] {
            for closed_below in [0.0f32, 0.05, 0.1, 0.15, 0.2] {
                for decide in [0.5f32, 0.7, 0.8, 0.9, 0.95, 0.98] {
                    for (rounded_open, closure_gate) in [0.3f32, 0.45, 0.6]
                        .into_iter()
                        .flat_map(|r| [0.25f32, 0.3, 0.4, 1.0].map(|g| (r, g)))
                    {
                        let rules = ShapeRules {
                            open_c,
                            open_d,
                            closed_below,
                            decide,
                            rounded_open,
                            closure_gate,
                            ..base
                        };
                        if rules.validate().is_err() {
                            continue;
                        }
                        let (r, _) = eval(&rules, &none);
                        if r > best.0 {
                            best = (r, rules);
                        }
                    }
                }
            }
        }
    }
    println!("best thresholds: r = {:.4} with {:?}", best.0, best.1);
    for rest_below in [0.1f32, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0] {
        for closed_below in [0.1f32, 0.15, 0.2] {
            let rules = ShapeRules {
                rest_below,
                closed_below,
                ..best.1
            };
            let (r, _) = eval(&rules, &none);
            println!("rest below {rest_below}, closed below {closed_below}: {r:.4}");
            if r > best.0 {
                best = (r, rules);
            }
        }
    }
    println!("best with rest gate: r = {:.4} with {:?}", best.0, best.1);
    let b = best.1;
    for rest_below in [0.15f32, 0.2, 0.25] {
        for open_c in [0.35f32, 0.4, 0.45, 0.5, 0.55] {
            for open_d in [0.6f32, 0.65, 0.75] {
                for decide in [0.8f32, 0.9, 0.95, 0.98] {
                    for closed_below in [0.05f32, 0.1, 0.15] {
                        let rules = ShapeRules {
                            rest_below,
                            open_c,
                            open_d,
                            decide,
                            closed_below,
                            ..b
                        };
                        if rules.validate().is_err() {
                            continue;
                        }
                        let (r, _) = eval(&rules, &none);
                        if r > best.0 {
                            best = (r, rules);
                        }
                    }
                }
            }
        }
    }
    println!("joint best: r = {:.4} with {:?}", best.0, best.1);
    for min_hold in [0.02, 0.04, 0.06, 0.08] {
        let rules = ShapeRules { min_hold, ..best.1 };
        println!(
            "joint best, min hold {:>3.0} ms: {:.4}",
            min_hold * 1000.0,
            eval(&rules, &none).0
        );
    }
    // A closure the opening estimate contradicts: lips-closed evidence ignored above a gate.
    for gate in [0.25f32, 0.3, 0.35, 0.4, 0.5, 0.6] {
        let t = move |a: &mut Analysis| {
            a.frames.iter_mut().for_each(|f| {
                if f.evidence.opening > gate {
                    f.evidence.lips_closed = 0.0
                }
            })
        };
        println!(
            "best rules, lips-closed only below opening {gate}: {:.4}",
            eval(&best.1, &t).0
        );
    }
    for (name, t) in &drops_again {
        println!("best rules, {name:>18}: {:.4}", eval(&best.1, t.as_ref()).0);
    }
    {
        // Per decided shape: how many video frames and the mean real opening (crop px).
        let mut acc = std::collections::BTreeMap::<char, (usize, f64)>::new();
        for (_, a, real, fps) in &data {
            let cues = a.cues(&best.1, &set);
            for (k, &r) in real.iter().enumerate() {
                let sh =
                    mouthsync::lipsync::shapes::shape_at(&cues, (k as f64 + 0.5) / fps, set.rest());
                let e = acc.entry(sh.letter()).or_default();
                e.0 += 1;
                e.1 += r;
            }
        }
        for (k, (n, s)) in acc {
            println!(
                "shape {k}: {n:>6} frames, mean real opening {:.2} px",
                s / n as f64
            );
        }
    }
    for w in [3usize, 5, 7, 9] {
        let smooth = move |a: &mut Analysis| {
            let o: Vec<f32> = a.frames.iter().map(|f| f.opening).collect();
            let h = w / 2;
            for (t, f) in a.frames.iter_mut().enumerate() {
                let (lo, hi) = (t.saturating_sub(h), (t + h + 1).min(o.len()));
                let m = o[lo..hi].iter().sum::<f32>() / (hi - lo) as f32;
                f.opening = m;
                f.evidence.opening = m;
            }
        };
        println!(
            "opening smoothed over {w} frames: {:.4}",
            eval(&best.1, &smooth).0
        );
    }
    for min_hold in [0.0, 0.02, 0.04, 0.06, 0.08, 0.1] {
        let rules = ShapeRules { min_hold, ..best.1 };
        println!(
            "min hold {:>3.0} ms: {:.4}",
            min_hold * 1000.0,
            eval(&rules, &none).0
        );
    }
    Ok(())
}
