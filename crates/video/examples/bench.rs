//! Timing: best-of-N wall time of decode and of tracking, per clip.
//! usage: bench VIDEO.mp4... (N = 5)
use std::path::Path;
use std::time::{Duration, Instant};

use mouthsync_video::{decode_mp4, MouthTracker};

fn main() {
    let tracker = MouthTracker::default();
    for p in std::env::args().skip(1) {
        let (mut dec, mut trk) = (Duration::MAX, Duration::MAX);
        for _ in 0..5 {
            let t0 = Instant::now();
            let v = decode_mp4(Path::new(&p)).expect("decode");
            let t1 = Instant::now();
            let t = tracker.track(&v.frames).expect("track");
            let t2 = Instant::now();
            std::hint::black_box(&t);
            dec = dec.min(t1 - t0);
            trk = trk.min(t2 - t1);
        }
        println!(
            "{p}: decode {:.1} ms, track {:.1} ms (best of 5)",
            dec.as_secs_f64() * 1e3,
            trk.as_secs_f64() * 1e3
        );
    }
}
