//! Known phones to mouth shapes on a speaker no model here has heard: timit-dev's "Don't ask me
//! to carry an oily rag like that" (sa2, said by every speaker) with its hand-labelled phones
//! given as phone timings. The lips close for the m of "me" (30 ms in some speakers' labels,
//! shorter than the minimum hold) and nowhere in "like that".

mod common;

use mouthsync::lipsync::shapes::{shape_at, Shape, ShapeRules, ShapeSet};
use mouthsync::lipsync::transcript::parse_phone_labels;
use mouthsync::lipsync::{Constraint, LipSync};
use std::path::{Path, PathBuf};

fn timit() -> PathBuf {
    common::shared().join("corpus/timit-dev")
}

/// `start end label` lines of a TIMIT .phn or .wrd file, times in seconds.
fn segments(path: &Path) -> Vec<(f64, f64, String)> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() >= 3).then(|| {
                (
                    f[0].parse::<f64>().unwrap() / 16_000.0,
                    f[1].parse::<f64>().unwrap() / 16_000.0,
                    f[2].to_string(),
                )
            })
        })
        .collect()
}

/// TIMIT's 61 phones as a `--phones` label file in the 39 CMU phones plus sil (as
/// tools/timit_cues.py writes them): a stop closure joins its release (or stands for its stop
/// when unreleased), silences are sil, the TIMIT-only phones fold into their CMU neighbours and a
/// glottal stop goes to the phone before it.
fn timit_labels(phn: &[(f64, f64, String)]) -> String {
    let release = |c: &str, r: &str| {
        matches!(
            (c, r),
            ("bcl", "b")
                | ("pcl", "p")
                | ("dcl", "d" | "jh")
                | ("tcl", "t" | "ch")
                | ("gcl", "g")
                | ("kcl", "k")
        )
    };
    let mut out: Vec<(f64, f64, String)> = Vec::new();
    let mut i = 0;
    while i < phn.len() {
        let (a, mut b, mut p) = phn[i].clone();
        i += 1;
        if p == "q" {
            if let Some(l) = out.last_mut() {
                l.1 = b;
            }
            continue;
        }
        if p.ends_with("cl") {
            if i < phn.len() && release(&p, &phn[i].2) {
                (b, p) = (phn[i].1, phn[i].2.clone());
                i += 1;
            } else {
                p.truncate(1);
            }
        }
        let p = match p.as_str() {
            "h#" | "pau" | "epi" => "sil",
            "ix" => "ih",
            "ax" | "ax-h" => "ah",
            "axr" => "er",
            "ux" => "uw",
            "el" => "l",
            "em" => "m",
            "en" | "nx" => "n",
            "eng" => "ng",
            "dx" => "d",
            "hv" => "hh",
            other => other,
        };
        out.push((a, b, p.to_string()));
    }
    out.iter()
        .map(|(a, b, p)| format!("{a:.4} {b:.4} {p}\n"))
        .collect()
}

#[test]
fn true_phones_close_the_lips_on_bilabials_only() {
    let ls = LipSync::bundled().unwrap();
    let (rules, set) = (ShapeRules::default(), ShapeSet::default());
    let mut checked = 0;
    for entry in std::fs::read_dir(timit()).unwrap() {
        let dir = entry.unwrap().path();
        let wav = dir.join("sa2.wav");
        if !wav.exists() {
            continue;
        }
        let text = std::fs::read_to_string(dir.join("sa2.txt")).unwrap();
        assert!(text.contains("Don't ask me to carry an oily rag like that"));
        let labels = timit_labels(&segments(&dir.join("sa2.phn")));
        let spans = parse_phone_labels(&labels, &dir.join("sa2.lab")).unwrap();
        let a = ls.analyse_file(&wav, &Constraint::Phones(spans)).unwrap();
        let cues = a.cues(&rules, &set);
        let phn = segments(&dir.join("sa2.phn"));
        let words = segments(&dir.join("sa2.wrd"));
        let word = |w: &str| words.iter().find(|x| x.2 == w).unwrap().clone();
        // The m of "me": some frame of it shows closed lips.
        let me = word("me");
        let m = phn
            .iter()
            .find(|p| p.2 == "m" && p.0 >= me.0 - 1e-9 && p.1 <= me.1 + 1e-9)
            .unwrap();
        let frames = |a: f64, b: f64| {
            let (a, b) = ((a * 100.0).round() as usize, (b * 100.0).round() as usize);
            (a..b.max(a + 1)).map(|k| (k as f64 + 0.5) / 100.0)
        };
        let shown = |t: f64| shape_at(&cues, t, set.rest());
        let name = dir.file_name().unwrap().to_string_lossy().to_string();
        assert!(
            frames(m.0, m.1).any(|t| shown(t) == Shape::A),
            "{name}: the m of \"me\" ({:.3}–{:.3} s) is not closed: {cues:?}",
            m.0,
            m.1
        );
        // No lips close in "like that": no A anywhere in it.
        let (like, that) = (word("like"), word("that"));
        let a_in = frames(like.0, that.1).find(|&t| shown(t) == Shape::A);
        assert!(
            a_in.is_none(),
            "{name}: A at {a_in:?} s in \"like that\" ({:.3}–{:.3} s): {cues:?}",
            like.0,
            that.1
        );
        checked += 1;
    }
    // The SPHERE file is another sentence: every speaker's sa2 is read.
    assert_eq!(checked, 8);
}
