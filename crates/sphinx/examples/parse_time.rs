//! Development timing of reading the bundled model, file by file.
use mouthsync_sphinx::model::*;
fn main() {
    let f = mouthsync_sphinx::bundled_files();
    let t = std::time::Instant::now();
    let m = Mdef::parse(f.mdef).unwrap();
    let a = t.elapsed();
    let t = std::time::Instant::now();
    let _c = Codebooks::parse(f.means, f.variances).unwrap();
    let b = t.elapsed();
    let t = std::time::Instant::now();
    let _w = MixtureWeights::parse(f.sendump).unwrap();
    let c = t.elapsed();
    let t = std::time::Instant::now();
    let _x = Transitions::parse(f.transition_matrices).unwrap();
    let d = t.elapsed();
    println!(
        "mdef {a:?} codebooks {b:?} weights {c:?} tmat {d:?}; {} phones",
        m.phones.len()
    );
}
