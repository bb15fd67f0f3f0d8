//! The lip-sync library stays free of the face's, the lab's and the server's dependencies: a
//! user of `mouthsync-lipsync` compiles no web server, database, plotting or video codec.

use std::process::Command;

#[test]
fn no_server_database_plotting_or_codec_in_the_tree() {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "-p",
            "mouthsync-lipsync",
            "-e",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let tree = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(names.contains(&"mouthsync-sphinx"), "{tree}");
    for banned in [
        "axum",
        "tokio",
        "hyper",
        "rusqlite",
        "plotters",
        "openh264",
        "openh264-sys2",
        "fdk-aac",
        "image",
        "mouthsync-render",
        "mouthsync-video",
    ] {
        assert!(
            !names.contains(&banned),
            "{banned} is in mouthsync-lipsync's dependency tree"
        );
    }
}
