//! The bundled model on a voice it never heard: held-out s1 utterances pitch-shifted by +400
//! cents (pitch and formants ×1.26, duration kept, so s1's video stays the truth). VTLN must find
//! the warp that undoes the shift, and the estimated mouth opening must follow the real mouth
//! about as well as on the unshifted audio and clearly better than without the warp (the
//! continuous opening: on four utterances the cues' correlation is too coarse to compare).

mod common;

use mouthsync::cue_eval::{real_opening, score};
use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, LipSync};
use mouthsync::speaker::WarpChoice;

#[test]
fn a_higher_voice_is_warped_back_and_its_cues_follow_the_mouth() {
    let grid = common::grid();
    let mut ls = LipSync::bundled().unwrap();
    let (rules, set) = (ShapeRules::default(), ShapeSet::default());
    let cents = 400.0;
    let expected_warp = 2f64.powf(-cents / 1200.0);
    let (mut plain, mut warped, mut unwarped) = (Vec::new(), Vec::new(), Vec::new());
    for id in ["bbas3a", "bgahzn", "pgae1a", "swbc3a"] {
        let x = mouthsync_audio::load_16k(&grid.join(format!("audio/{id}.flac")))
            .unwrap()
            .samples;
        let shifted = mouthsync_audio::pitch_shift(&x, 16_000, cents).unwrap();
        let (real, fps) = real_opening(
            &mouthsync::bundled::default_model().unwrap().face.tracker,
            &grid.join(format!("video/{id}.mp4")),
        )
        .unwrap();
        let mut r = |samples: &[f32], warp: WarpChoice| {
            ls.warp = warp;
            let a = ls.analyse(samples, &Constraint::None).unwrap();
            {
                let s = score(id, &a, &real, fps, &rules, &set);
                eprintln!(
                    "  {id} {warp:?}: cues {:.3} opening {:.3}",
                    s.cues, s.opening
                );
                (s.opening, a.adaptation.unwrap())
            }
        };
        let (r0, a0) = r(&x, WarpChoice::Auto);
        let (r1, a1) = r(&shifted, WarpChoice::Auto);
        let (r2, _) = r(&shifted, WarpChoice::Off);
        assert!(
            (a0.warp - 1.0).abs() <= 0.04,
            "{id}: s1 itself warped by {}",
            a0.warp
        );
        assert!(
            (a1.warp - expected_warp).abs() <= 0.05,
            "{id}: warp {} for +{cents} cents, expected {expected_warp:.3}",
            a1.warp
        );
        assert!(a1.estimated && a1.log_likelihood_gain > 0.0, "{a1:?}");
        eprintln!("{id}: opening r {r0:.3} plain, {r1:.3} shifted, {r2:.3} shifted without warp");
        plain.push(r0);
        warped.push(r1);
        unwarped.push(r2);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (p, w, u) = (mean(&plain), mean(&warped), mean(&unwarped));
    assert!(
        w >= p - 0.08,
        "shifted voice: cue r {w:.3} against {p:.3} unshifted"
    );
    assert!(
        w >= u + 0.03,
        "VTLN gains nothing: {w:.3} with, {u:.3} without"
    );
}
