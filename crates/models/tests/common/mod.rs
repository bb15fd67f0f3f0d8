//! What the model crate's integration tests share: small training settings that train in
//! seconds, a silent progress callback and the error measure between two estimates. Each test
//! binary uses only part of it.
#![allow(dead_code)]

use mouthsync_models::avpm::AvpmConfig;
use mouthsync_models::clg::RegressionConfig;
use mouthsync_models::network::NetworkConfig;

/// Training progress nobody reads.
pub fn quiet(_: &str) {}

/// Mean absolute error per value between two `T × 90` matrices.
pub fn mae(a: &[f32], b: &[f32]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() as f64)
        .sum::<f64>()
        / a.len() as f64
}

/// The AVPM with two components per state, 3 label EM and 2 embedded iterations.
pub fn small_avpm_config() -> AvpmConfig {
    AvpmConfig {
        n_mix: 2,
        label_iters: 3,
        embedded_iters: 2,
        ..AvpmConfig::default()
    }
}

/// The CLG with a ridge map over ±1 frame and 8 principal directions.
pub fn small_linear_stream() -> RegressionConfig {
    RegressionConfig {
        context: 1,
        components: 8,
        ..RegressionConfig::linear()
    }
}

/// [`small_linear_stream`] with a two-member network of one 64-unit layer as its shared mean.
pub fn small_network_stream() -> RegressionConfig {
    RegressionConfig {
        network: Some(NetworkConfig {
            context: 1,
            hidden: vec![64],
            epochs: 30,
            batch: 64,
            learning_rate: 3e-3,
            members: 2,
            smooth: 0,
            ..NetworkConfig::default()
        }),
        ..small_linear_stream()
    }
}
