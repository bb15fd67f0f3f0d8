//! Rewrites a face file in the current format (a face of format 1 becomes a format-2 face of
//! one snippet without jumps: the same clip played back and forth, the same renders).
//!
//! ```sh
//! cargo run --release -p mouthsync-render --example upgrade_face -- assets/default/face.bin assets/default/face.bin
//! ```

use std::path::Path;

use mouthsync_render::FaceAssets;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, output] = args.as_slice() else {
        return Err("usage: upgrade_face IN.bin OUT.bin".into());
    };
    let face = FaceAssets::load(Path::new(input)).map_err(|e| e.to_string())?;
    face.save(Path::new(output)).map_err(|e| e.to_string())?;
    println!(
        "{output}: {} bytes, {} base frames in {} snippet(s), {} jumps",
        face.byte_size(),
        face.base.frames.len(),
        face.base.segments.len(),
        face.base.jumps.len()
    );
    Ok(())
}
