use mouthsync_models::avpm::synth::{SynthConfig, SynthSource};
use mouthsync_models::avpm::{self, AvpmConfig};
use mouthsync_models::invert::InvertOptions;
use mouthsync_models::AvStructure;

fn mae(a: &[f32], b: &[f32]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() as f64)
        .sum::<f64>()
        / a.len() as f64
}

#[test]
fn scratch() {
    for (an, vn) in [(1.0, 0.3), (1.0, 1.0), (0.5, 1.0), (0.5, 0.5), (0.3, 1.0)] {
        let src = SynthSource::new(SynthConfig {
            audio_noise: an,
            visual_noise: vn,
            ..SynthConfig::default()
        })
        .unwrap();
        let train = src.corpus(120, 1);
        let test = src.corpus(10, 2);
        let cfg = AvpmConfig {
            n_mix: 2,
            label_iters: 3,
            embedded_iters: 2,
            ..AvpmConfig::default()
        };
        let model = avpm::train(&train.utterances, &cfg, &|_| {}).unwrap();
        let mean = model.visual_global_mean();
        let (mut tot, mut base) = (0.0, 0.0);
        for (u, clean) in test.utterances.iter().zip(&test.clean_visual) {
            let inv = model
                .invert(&u.audio, u.n_frames, &InvertOptions::default())
                .unwrap();
            tot += mae(&inv.visual, clean);
            let m: Vec<f32> = (0..u.n_frames)
                .flat_map(|_| mean.iter().map(|&x| x as f32))
                .collect();
            base += mae(&m, clean);
            if u.id == "synth0000" {
                eprintln!("{:?} {}", inv.log_likelihoods, inv.iterations);
            }
        }
        eprintln!(
            "an {an} vn {vn}: MAE {:.4} base {:.4}",
            tot / 10.0,
            base / 10.0
        );
    }
}
