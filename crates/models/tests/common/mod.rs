//! What the model crate's integration tests share: small visual-stream settings that train in
//! seconds, and a silent progress callback.

use mouthsync_models::clg::RegressionConfig;
use mouthsync_models::network::NetworkConfig;

/// Training progress nobody reads.
pub fn quiet(_: &str) {}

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
