//! Development measurement: phone recognition on a TIMIT-layout directory against its
//! hand labels (frame agreement over 39 phones + silence, and bilabial events hit by a
//! recognised M/B/P). `cargo run --release -p mouthsync-sphinx --example timit_phones -- DIR
//! [LM_WEIGHT INSERTION] [SPEAKER_PREFIX...]` (`UNADAPTED=1`: without the speaker adaptation).
use mouthsync_sphinx::{LoopWeights, Recogniser};
use std::path::Path;

fn read_wav(p: &Path) -> Vec<f32> {
    let b = std::fs::read(p).unwrap();
    let (start, len) = if b.starts_with(b"NIST_1A") {
        let h: usize = std::str::from_utf8(&b[8..16])
            .unwrap()
            .trim()
            .parse()
            .unwrap();
        (h, b.len() - h)
    } else {
        let mut i = 12;
        loop {
            let id = &b[i..i + 4];
            let n = u32::from_le_bytes([b[i + 4], b[i + 5], b[i + 6], b[i + 7]]) as usize;
            if id == b"data" {
                break (i + 8, n.min(b.len() - i - 8));
            }
            i += 8 + n;
        }
    };
    b[start..start + len]
        .chunks_exact(2)
        .map(|c| i16::from_le_bytes([c[0], c[1]]) as f32 / 32768.0)
        .collect()
}

fn map61(p: &str) -> &str {
    match p {
        "h#" | "pau" | "epi" => "SIL",
        "bcl" => "B",
        "pcl" => "P",
        "dcl" => "D",
        "tcl" => "T",
        "gcl" => "G",
        "kcl" => "K",
        "ix" => "IH",
        "ax" | "ax-h" => "AH",
        "axr" => "ER",
        "ux" => "UW",
        "el" => "L",
        "em" => "M",
        "en" => "N",
        "eng" => "NG",
        "nx" => "N",
        "dx" => "D",
        "hv" => "HH",
        "q" => "SIL",
        _ => "",
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let dir = Path::new(&a[1]);
    let rec0 = Recogniser::bundled().unwrap();
    let rec = if a.len() > 3 {
        rec0.with_weights(LoopWeights {
            lm_weight: a[2].parse().unwrap(),
            insertion: a[3].parse().unwrap(),
            bilabial: std::env::var("BILABIAL").map_or(0.0, |v| v.parse().unwrap()),
        })
    } else {
        rec0.with_weights(rec0.weights())
    };
    let prefixes: Vec<&String> = a.iter().skip(4).collect();
    let (mut agree, mut total, mut bil, mut bil_hit, mut n_rec, mut n_ref) = (0, 0, 0, 0, 0, 0);
    let mut false_bil = 0;
    let t0 = std::time::Instant::now();
    let mut audio_s = 0.0;
    let mut spk: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir() && p.file_name().unwrap() != "rhubarb")
        .collect();
    spk.sort();
    for s in spk {
        let name = s.file_name().unwrap().to_string_lossy().to_string();
        if !prefixes.is_empty() && !prefixes.iter().any(|p| name.starts_with(p.as_str())) {
            continue;
        }
        let mut files: Vec<_> = std::fs::read_dir(&s)
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "wav"))
            .collect();
        files.sort();
        for w in files {
            let x = read_wav(&w);
            audio_s += x.len() as f64 / 16000.0;
            let t1 = std::time::Instant::now();
            let f = rec.features(&x);
            let t2 = std::time::Instant::now();
            // `UNADAPTED=1`: one pass over the features as they are.
            let path = if std::env::var("UNADAPTED").is_ok() {
                rec.recognise_unadapted(&f).unwrap()
            } else {
                rec.recognise(f.clone()).unwrap()
            };
            if std::env::var("TIMING").is_ok() {
                eprintln!(
                    "features {:?} decode {:?} frames {}",
                    t2 - t1,
                    t2.elapsed(),
                    f.len()
                );
            }
            let mut hyp = vec![""; f.len()];
            for seg in &path.segments {
                for h in hyp.iter_mut().take(seg.end).skip(seg.start) {
                    *h = rec.phone_name(seg.label);
                }
            }
            n_rec += path
                .segments
                .iter()
                .filter(|s| rec.phone_name(s.label) != "SIL")
                .count();
            let phn = std::fs::read_to_string(w.with_extension("phn")).unwrap();
            let mut refs = vec![];
            for l in phn.lines() {
                let v: Vec<&str> = l.split_whitespace().collect();
                let (a, b): (usize, usize) = (v[0].parse().unwrap(), v[1].parse().unwrap());
                let m = map61(v[2]);
                let m = if m.is_empty() { v[2] } else { m };
                refs.push((a, b, v[2].to_string(), m.to_uppercase()));
            }
            // frame centre at 160 t + 200
            for (t, h) in hyp.iter().enumerate() {
                let c = 160 * t + 200;
                if let Some(r) = refs.iter().find(|r| r.0 <= c && c < r.1) {
                    total += 1;
                    if r.3 == *h {
                        agree += 1;
                    }
                }
            }
            // recognised bilabials outside any labelled one (±20 ms)
            for seg in &path.segments {
                if matches!(rec.phone_name(seg.label), "M" | "B" | "P") {
                    let (a, b) = (seg.start * 160 + 200, seg.end * 160 + 200);
                    let near = refs.iter().any(|r| {
                        matches!(r.2.as_str(), "m" | "em" | "b" | "p" | "bcl" | "pcl")
                            && r.0 < b + 320
                            && a < r.1 + 320
                    });
                    if !near {
                        false_bil += 1;
                    }
                }
            }
            // bilabial events
            let mut i = 0;
            while i < refs.len() {
                let r = &refs[i];
                let (mut a, mut b) = (r.0, r.1);
                let is_b = matches!(r.2.as_str(), "m" | "em" | "b" | "p" | "bcl" | "pcl");
                if is_b {
                    if (r.2 == "bcl" || r.2 == "pcl")
                        && i + 1 < refs.len()
                        && matches!(refs[i + 1].2.as_str(), "b" | "p")
                    {
                        b = refs[i + 1].1;
                        i += 1;
                    }
                    a = a.min(b);
                    bil += 1;
                    let hit = hyp.iter().enumerate().any(|(t, h)| {
                        let c = 160 * t + 200;
                        c >= a && c < b && matches!(*h, "M" | "B" | "P")
                    });
                    if hit {
                        bil_hit += 1;
                    }
                }
                if r.3 != "SIL" {
                    n_ref += 1;
                }
                i += 1;
            }
        }
    }
    println!(
        "frames agree {:.3} ({agree}/{total}); bilabials hit {:.3} ({bil_hit}/{bil}); false bilabials {false_bil}; phones rec/ref {n_rec}/{n_ref}; {:.1}x real time",
        agree as f64 / total as f64,
        bil_hit as f64 / bil as f64,
        audio_s / t0.elapsed().as_secs_f64()
    );
}
#[allow(dead_code)]
fn timing() {}
