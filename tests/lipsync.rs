//! `mouthsync cues`, `tracks` and `stream` end to end with the bundled AVAM on held-out GRID
//! utterances (the dev split), the Rhubarb formats, the dialog/phones constraints and bad input.

mod common;

use mouthsync::cue_eval::{real_opening, score};
use mouthsync::lipsync::shapes::{Shape, ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, LipSync};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

fn audio(id: &str) -> PathBuf {
    common::grid().join(format!("audio/{id}.flac"))
}

fn run_ok(args: &[&str]) -> String {
    let o = bin().args(args).output().unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// GRID word alignment in seconds: (start, end, word).
fn words(id: &str) -> Vec<(f64, f64, String)> {
    std::fs::read_to_string(common::grid().join(format!("align/{id}.align")))
        .unwrap()
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() == 3).then(|| {
                (
                    f[0].parse::<f64>().unwrap() / 25000.0,
                    f[1].parse::<f64>().unwrap() / 25000.0,
                    f[2].to_string(),
                )
            })
        })
        .collect()
}

fn duration(id: &str) -> f64 {
    mouthsync_audio::decode_file(&audio(id))
        .unwrap()
        .duration_secs()
}

/// Parses TSV cues and checks Rhubarb's layout: first at 0.00, times non-decreasing on the
/// 10 ms grid, valid shapes, last line = end of the recording with the closed mouth.
fn check_tsv(tsv: &str, dur: f64, rest: char) -> Vec<(f64, char)> {
    let rows: Vec<(f64, char)> = tsv
        .lines()
        .map(|l| {
            let (t, s) = l.split_once('\t').expect("tab-separated");
            assert_eq!(t.len() - t.find('.').unwrap(), 3, "two decimals: {t}");
            assert_eq!(s.len(), 1, "one letter: {s}");
            let c = s.chars().next().unwrap();
            assert!(Shape::from_letter(c).is_some(), "{c}");
            (t.parse::<f64>().unwrap(), c)
        })
        .collect();
    assert!(rows.len() >= 3);
    assert_eq!(rows[0].0, 0.0);
    for w in rows.windows(2) {
        assert!(w[1].0 >= w[0].0, "{:?}", w);
    }
    let last = rows.last().unwrap();
    assert_eq!(last.1, rest);
    assert!(
        (last.0 - (dur * 100.0).floor() / 100.0).abs() < 1e-9,
        "{last:?} vs {dur}"
    );
    rows
}

#[test]
fn cues_in_all_four_formats_follow_rhubarbs_layout() {
    let id = "bbas3a";
    let a = audio(id);
    let a = a.to_str().unwrap();
    let dur = duration(id);
    let tsv = run_ok(&["cues", a]);
    let rows = check_tsv(&tsv, dur, 'X');
    // The speech (0.98–2.26 s in the GRID alignment) is not rest; the mouth is at rest at the
    // start and at the end (in between the speaker opens the mouth to breathe in, 0.3–0.85 s,
    // and the cues may show it).
    let w = words(id);
    let (speech_start, speech_end) = (w[1].0, w[w.len() - 2].1);
    let at = |t: f64| rows.iter().rev().find(|r| r.0 <= t).unwrap().1;
    assert_eq!(at(0.1), 'X');
    assert_eq!(at(2.9), 'X');
    assert!("BCDEFGH".contains(at(1.5)), "{tsv}");
    let in_speech = rows
        .iter()
        .filter(|r| r.0 > speech_start - 0.05 && r.0 < speech_end)
        .count();
    assert!(in_speech >= 5, "{tsv}");

    let json = run_ok(&["cues", a, "-f", "json"]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["metadata"]["soundFile"]
        .as_str()
        .unwrap()
        .ends_with("bbas3a.flac"));
    assert!(
        (v["metadata"]["duration"].as_f64().unwrap() - (dur * 100.0).floor() / 100.0).abs() < 1e-9
    );
    let cues = v["mouthCues"].as_array().unwrap();
    assert_eq!(cues.len(), rows.len() - 1);
    assert_eq!(cues[0]["start"], 0.0);
    for (c, r) in cues.iter().zip(&rows) {
        assert_eq!(c["start"].as_f64().unwrap(), r.0);
        assert_eq!(c["value"].as_str().unwrap().chars().next().unwrap(), r.1);
    }
    for w in cues.windows(2) {
        assert_eq!(w[0]["end"], w[1]["start"]);
    }
    // Two decimals, as Rhubarb writes them.
    assert!(json.contains("\"start\": 0.00,"));

    let xml = run_ok(&["cues", a, "-f", "xml"]);
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n"));
    assert!(xml.trim_end().ends_with("</rhubarbResult>"));
    let n_xml = xml.matches("<mouthCue start=\"").count();
    assert_eq!(n_xml, cues.len());
    assert_eq!(xml.matches("</mouthCue>").count(), n_xml);

    let dat = run_ok(&[
        "cues",
        a,
        "-f",
        "dat",
        "--dat-frame-rate",
        "30",
        "--dat-preston-blair",
    ]);
    let mut lines = dat.lines();
    assert_eq!(lines.next(), Some("MohoSwitch1"));
    let keys: Vec<(i64, String)> = lines
        .map(|l| {
            let (f, s) = l.split_once(' ').unwrap();
            (f.parse().unwrap(), s.to_string())
        })
        .collect();
    assert_eq!(keys[0].0, 1);
    assert!(keys.windows(2).all(|w| w[1].0 > w[0].0));
    let names = ["MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"];
    assert!(keys.iter().all(|k| names.contains(&k.1.as_str())), "{dat}");
    assert_eq!(keys.last().unwrap().1, "rest");

    // Basic shapes only: no G, H or X anywhere; the closing line is A.
    let basic = run_ok(&["cues", a, "--extended-shapes", ""]);
    let rows = check_tsv(&basic, dur, 'A');
    assert!(rows.iter().all(|r| "ABCDEF".contains(r.1)), "{basic}");
}

#[test]
fn cue_openness_follows_the_real_mouth_better_than_loudness_and_phone_lookup() {
    let ls = LipSync::bundled().unwrap();
    let (rules, set) = (ShapeRules::default(), ShapeSet::default());
    let (mut ours, mut loud, mut lookup) = (Vec::new(), Vec::new(), Vec::new());
    // Held out of all training: the dev split (every 10th sorted id).
    for id in ["bbas3a", "bbbm2p", "bgahzn", "lrbr5s"] {
        let a = ls.analyse_file(&audio(id), &Constraint::None).unwrap();
        let (real, fps) = real_opening(
            &mouthsync::bundled::default_model().unwrap().face.tracker,
            &common::grid().join(format!("video/{id}.mp4")),
        )
        .unwrap();
        let s = score(id, &a, &real, fps, &rules, &set);
        eprintln!(
            "{id}: cues r = {:.3}, loudness cues r = {:.3}, phone-lookup cues r = {:.3}",
            s.cues, s.loudness_cues, s.phone_cues
        );
        ours.push(s.cues);
        loud.push(s.loudness_cues);
        lookup.push(s.phone_cues);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    // Measured 0.779 (0.844, 0.822, 0.792, 0.659); deterministic, so the bound is the figure
    // less what other machines' floating point and a shape flipping at a threshold can move.
    assert!(mean(&ours) > 0.75, "{ours:?}");
    assert!(mean(&ours) > mean(&loud), "ours {ours:?} loudness {loud:?}");
    // Articulators + estimated opening beat a phone lookup from the same recogniser.
    assert!(
        mean(&ours) > mean(&lookup),
        "ours {ours:?} lookup {lookup:?}"
    );
}

#[test]
fn dialog_and_phone_timings_constrain_the_cues() {
    let id = "bbas3a";
    let dir = tempfile::tempdir().unwrap();
    let dialog = dir.path().join("line.txt");
    std::fs::write(&dialog, "Bin blue at S three again.\n").unwrap();
    let a = audio(id);
    let a = a.to_str().unwrap();
    let tsv = run_ok(&["cues", a, "--dialog", dialog.to_str().unwrap()]);
    let rows = check_tsv(&tsv, duration(id), 'X');
    // The lips close for the B of "blue" (mid-utterance): an A cue spans the word's onset.
    let w = words(id);
    let onset = w.iter().find(|x| x.2 == "blue").unwrap().0;
    let spans: Vec<(f64, f64, char)> = rows.windows(2).map(|p| (p[0].0, p[1].0, p[0].1)).collect();
    assert!(
        spans
            .iter()
            .any(|s| s.2 == 'A' && s.0 <= onset + 0.03 && s.1 >= onset - 0.1),
        "no closure at the onset of blue ({onset}): {tsv}"
    );
    // External phone timings (here: the forced alignment of the dialog, written as a phone
    // label file) are used as given: every bilabial of 40 ms or more shows closed lips (A, or
    // X where a short closure joins the rest before the first word).
    let states = common::forced_alignment(&audio(id), "bin blue at s three again");
    let mut spans: Vec<(usize, usize, u16)> = Vec::new();
    for (t, &(p, st)) in states.iter().enumerate() {
        match spans.last_mut() {
            Some(l) if l.2 == p && (st > 0 || states[t - 1].1 == 0) => l.1 = t + 1,
            _ => spans.push((t, t + 1, p)),
        }
    }
    let mut lab = String::from("# start end phone\n");
    for &(a, b, p) in &spans {
        lab.push_str(&format!(
            "{:.2} {:.2} {}\n",
            a as f64 / 100.0,
            b as f64 / 100.0,
            mouthsync::phones::phone_name(p as usize)
        ));
    }
    let phones = dir.path().join("phones.lab");
    std::fs::write(&phones, &lab).unwrap();
    let tsv = run_ok(&["cues", a, "--phones", phones.to_str().unwrap()]);
    let rows = check_tsv(&tsv, duration(id), 'X');
    let cue_spans: Vec<(f64, f64, char)> =
        rows.windows(2).map(|p| (p[0].0, p[1].0, p[0].1)).collect();
    let bilabial = ["B", "M", "P"];
    let mut checked = 0;
    for &(a, b, p) in &spans {
        let name = mouthsync::phones::phone_name(p as usize);
        if bilabial.contains(&name) && b - a >= 4 {
            let (s, e) = (a as f64 / 100.0, b as f64 / 100.0);
            assert!(
                cue_spans
                    .iter()
                    .any(|c| "AX".contains(c.2) && c.0 < e && c.1 > s),
                "{name} at {s}-{e} has no closed-lips cue:\n{lab}\n{tsv}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 1, "{lab}");
}

fn features_rows(a: &str) -> usize {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.csv");
    run_ok(&["features", a, "-o", out.to_str().unwrap()]);
    std::fs::read_to_string(out).unwrap().lines().count()
}

#[test]
fn tracks_give_normalised_posteriors_per_frame() {
    let a = audio("bbbm2p");
    let a = a.to_str().unwrap();
    let n = features_rows(a);
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("t.json");
    run_ok(&["tracks", a, "-o", json.to_str().unwrap()]);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), n);
    // The speaker normalisation is reported: s1's own voice needs (almost) no warp.
    let sn = &v["metadata"]["speakerNormalisation"];
    assert_eq!(sn["cmvn"], true, "{sn}");
    assert_eq!(sn["warpEstimated"], true, "{sn}");
    assert!((sn["warp"].as_f64().unwrap() - 1.0).abs() <= 0.04, "{sn}");
    // A forced warp is used as given.
    let forced = dir.path().join("forced.json");
    run_ok(&[
        "tracks",
        a,
        "--warp",
        "0.85",
        "-o",
        forced.to_str().unwrap(),
    ]);
    let f: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&forced).unwrap()).unwrap();
    assert_eq!(f["metadata"]["speakerNormalisation"]["warp"], 0.85);
    assert_eq!(
        f["metadata"]["speakerNormalisation"]["warpEstimated"],
        false
    );
    let (mut open_speech, mut n_speech) = (0.0, 0usize);
    let (mut open_rest, mut n_rest) = (0.0, 0usize);
    for f in frames {
        for (_, vals) in f["articulators"].as_object().unwrap() {
            let s: f64 = vals
                .as_object()
                .unwrap()
                .values()
                .map(|x| x.as_f64().unwrap())
                .sum();
            assert!((s - 1.0).abs() < 0.01, "{f}");
        }
        let jaw = f["arkit"]["jawOpen"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&jaw));
        if f["silence"].as_f64().unwrap() > 0.9 {
            open_rest += jaw;
            n_rest += 1;
        } else {
            open_speech += jaw;
            n_speech += 1;
        }
    }
    // GRID utterances start and end in silence, and are mostly speech.
    assert!(
        n_rest >= 20 && n_speech >= 100,
        "{n_rest} rest, {n_speech} speech"
    );
    let (open_speech, open_rest) = (open_speech / n_speech as f64, open_rest / n_rest as f64);
    eprintln!("mean jawOpen: speech {open_speech:.3}, rest {open_rest:.3}");
    // The jaw opens in speech and rests in silence: the mean opening differs by a margin.
    assert!(
        open_speech > open_rest + JAW_MARGIN,
        "mean jawOpen: speech {open_speech}, rest {open_rest}"
    );
    let csv = dir.path().join("t.csv");
    run_ok(&["tracks", a, "-o", csv.to_str().unwrap()]);
    let text = std::fs::read_to_string(&csv).unwrap();
    // The metadata comment, the header, a row per frame.
    assert_eq!(text.lines().count(), n + 2);
    assert!(text.lines().next().unwrap().starts_with("# {"));
    assert!(text
        .lines()
        .nth(1)
        .unwrap()
        .starts_with("time,shape,opening"));
}

/// How much more the jaw opens on average in speech than in silence (ARKit weight, 0–1).
const JAW_MARGIN: f64 = 0.15;

fn stream_lines(input: &[u8], extra: &[&str]) -> (bool, Vec<serde_json::Value>, String) {
    let (ok, lines, err) = common::run_stream(input, extra);
    let json = lines
        .iter()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    (ok, json, err)
}

#[test]
fn stream_matches_the_offline_analysis_frame_for_frame() {
    let id = "bgahzn";
    let a16 = mouthsync_audio::load_16k(&audio(id)).unwrap();
    // The stream still takes its phones from the AVAM's own loop (a fixed-lag phone
    // recogniser is not there yet): it is held to the offline analysis of the same source.
    let mut ls = LipSync::bundled().unwrap();
    ls.phone_source = mouthsync::lipsync::PhoneSource::Avam;
    let offline = ls.analyse(&a16.samples, &Constraint::None).unwrap();
    // WAV at 48 kHz through the streaming resampler, and raw 16 kHz PCM.
    let a48 = mouthsync_audio::resample(&a16, 48_000).unwrap();
    let (ok, lines, err) = stream_lines(
        &common::wav_bytes(&a48.samples, 48_000),
        &["--latency-ms", "200"],
    );
    assert!(ok, "{err}");
    assert!(
        (lines.len() as i64 - offline.frames.len() as i64).abs() <= 2,
        "{} lines vs {} frames",
        lines.len(),
        offline.frames.len()
    );
    for (i, l) in lines.iter().enumerate() {
        assert!((l["time"].as_f64().unwrap() - i as f64 / 100.0).abs() < 1e-6);
    }
    let so: Vec<f64> = lines
        .iter()
        .map(|l| l["opening"].as_f64().unwrap())
        .collect();
    let oo: Vec<f64> = offline
        .frames
        .iter()
        .map(|f| f64::from(f.opening))
        .collect();
    let r = mouthsync::cue_eval::pearson(&so, &oo);
    assert!(r > 0.9, "stream vs offline opening r = {r}");
    agrees_with_offline(&lines, &offline, "48 kHz WAV, 200 ms");

    let raw = mouthsync_audio::pcm16(&a16.samples);
    let (ok, lines16, err) = stream_lines(&raw, &["--latency-ms", "120"]);
    assert!(ok, "{err}");
    assert_eq!(lines16.len(), offline.frames.len());
    let s16: Vec<f64> = lines16
        .iter()
        .map(|l| l["opening"].as_f64().unwrap())
        .collect();
    assert!(mouthsync::cue_eval::pearson(&s16, &oo) > 0.85);
    agrees_with_offline(&lines16, &offline, "16 kHz PCM, 120 ms");
}

/// The stream's frames against the offline analysis beyond the opening's correlation: the
/// opening's scale (mean and spread), every articulator posterior, and the shapes.
fn agrees_with_offline(
    lines: &[serde_json::Value],
    offline: &mouthsync::lipsync::Analysis,
    what: &str,
) {
    let n = lines.len().min(offline.frames.len());
    let shapes = offline.shapes(&ShapeRules::default());
    let set = ShapeSet::default();
    let (mut so, mut oo) = (Vec::new(), Vec::new());
    let (mut art_sum, mut art_max, mut art_n) = (0.0f64, 0.0f64, 0usize);
    let mut same_shape = 0usize;
    for t in 0..n {
        let l = &lines[t];
        let f = &offline.frames[t];
        so.push(l["opening"].as_f64().unwrap());
        oo.push(f64::from(f.opening));
        let arts = l["articulators"].as_object().unwrap();
        for (name, vals) in arts {
            for (value, p) in vals.as_object().unwrap() {
                let off = f64::from(f.articulator(name, value).expect("known articulator"));
                let d = (p.as_f64().unwrap() - off).abs();
                art_sum += d;
                art_max = art_max.max(d);
                art_n += 1;
            }
        }
        if l["shape"].as_str().unwrap() == set.map(shapes[t]).to_string() {
            same_shape += 1;
        }
    }
    assert_eq!(
        art_n,
        n * mouthsync::lipsync::N_VALUES,
        "{what}: articulator values per frame"
    );
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| {
        let m = mean(v);
        (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64).sqrt()
    };
    let (ms, mo, ss, sdo) = (mean(&so), mean(&oo), sd(&so), sd(&oo));
    let art_mean = art_sum / art_n as f64;
    let shape_share = same_shape as f64 / n as f64;
    eprintln!(
        "{what}: opening mean {ms:.3} vs {mo:.3}, sd {ss:.3} vs {sdo:.3}; articulator \
         posteriors differ by {art_mean:.4} on average, {art_max:.3} at most; shapes agree on \
         {:.1} % of {n} frames",
        100.0 * shape_share
    );
    assert!(
        (ms - mo).abs() < STREAM_OPENING_MEAN,
        "{what}: opening mean {ms} vs {mo}"
    );
    assert!(
        (ss / sdo - 1.0).abs() < STREAM_OPENING_SCALE,
        "{what}: opening sd {ss} vs {sdo}"
    );
    assert!(
        art_mean < STREAM_ARTICULATOR_MEAN,
        "{what}: articulator posteriors differ by {art_mean} on average"
    );
    assert!(
        shape_share > STREAM_SHAPES_AGREE,
        "{what}: shapes agree on only {shape_share} of the frames"
    );
}

/// Margins of the stream against the offline analysis on bgahzn: difference of the mean
/// opening (measured 0.042 at 200 ms, 0.047 at 120 ms), relative difference of its standard
/// deviation (0.04, 0.07), mean absolute difference of the articulator posteriors (0.089,
/// 0.090), share of frames with the same shape (72 %, 62.5 %).
const STREAM_OPENING_MEAN: f64 = 0.07;
const STREAM_OPENING_SCALE: f64 = 0.15;
const STREAM_ARTICULATOR_MEAN: f64 = 0.11;
const STREAM_SHAPES_AGREE: f64 = 0.60;

#[test]
fn stream_latency_settings_are_the_documented_ones() {
    use mouthsync::lipsync::stream::{LipStream, StreamConfig};
    // README: `stream` defaults to a latency of 195 ms (docs/results.md: `--latency-ms 200` is
    // lag 90 ms + hop 50 ms, `--latency-ms 120` is 10 + 50 ms), 80–2000 ms accepted.
    let c200 = StreamConfig::for_latency_ms(200.0).unwrap();
    assert_eq!((c200.lag, c200.hop, c200.context), (9, 5, 60));
    assert_eq!(c200.latency_ms(), 195.0);
    let c120 = StreamConfig::for_latency_ms(120.0).unwrap();
    assert_eq!((c120.lag, c120.hop, c120.context), (1, 5, 60));
    for ms in [130.0, 195.0, 200.0, 500.0, 2000.0] {
        let c = StreamConfig::for_latency_ms(ms).unwrap();
        assert!(c.latency_ms() <= ms, "{ms}: {c:?}");
        assert!(c.latency_ms() > ms - 10.0, "{ms}: {c:?} wastes latency");
    }
    assert!(StreamConfig::for_latency_ms(80.0).is_ok());
    for ms in [79.0, 2001.0, f64::NAN] {
        assert!(StreamConfig::for_latency_ms(ms).is_err(), "{ms}");
    }
    // The verb's default is the 200 ms setting.
    let o = common::stream_output(&mouthsync_audio::pcm16(&vec![0.0; 8000]), &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("lag 90 ms, hop 50 ms: latency 195 ms"),
        "{err}"
    );
    // What the settings do: with audio arriving in 10 ms packets, each frame comes out after
    // `lag` frames of its future have arrived and within the stated latency of its end, in
    // blocks of `hop` frames.
    let ls = LipSync::bundled().unwrap();
    let a16 = mouthsync_audio::load_16k(&audio("bgahzn")).unwrap();
    for cfg in [c200, c120] {
        let mut lip = LipStream::new(&ls, cfg, ShapeRules::default(), ShapeSet::default()).unwrap();
        let (mut n_out, mut min_ms, mut max_ms) = (0usize, f64::MAX, 0.0f64);
        for (k, packet) in a16.samples.chunks(160).enumerate() {
            let frames = lip.push(packet).unwrap();
            if frames.is_empty() {
                continue;
            }
            assert_eq!(
                frames.len() % cfg.hop,
                0,
                "{cfg:?}: {} frames at once",
                frames.len()
            );
            let arrived_ms = 10.0 * (k + 1) as f64;
            for f in &frames {
                let t = f.index;
                assert_eq!(t, n_out, "frames in order");
                n_out += 1;
                let delay = arrived_ms - 10.0 * (t + 1) as f64;
                min_ms = min_ms.min(delay);
                max_ms = max_ms.max(delay);
            }
        }
        let rest = lip.finish().unwrap();
        let n_frames = (a16.samples.len() - 400) / 160 + 1;
        assert_eq!(n_out + rest.len(), n_frames, "{cfg:?}");
        eprintln!(
            "{cfg:?}: delay {min_ms} to {max_ms} ms (stated ≤ {})",
            cfg.latency_ms()
        );
        assert!(min_ms >= 10.0 * cfg.lag as f64, "{cfg:?}: {min_ms} ms");
        assert!(max_ms <= cfg.latency_ms(), "{cfg:?}: {max_ms} ms");
        // ... and the lag is used, not squandered: the spread is the hop.
        assert!(
            max_ms - min_ms <= 10.0 * cfg.hop as f64,
            "{cfg:?}: {min_ms}..{max_ms}"
        );
    }
}

#[test]
fn lip_sync_verbs_reject_bad_input_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let text = dir.path().join("x.wav");
    std::fs::write(&text, "not audio").unwrap();
    let a = audio("bbaf2n");
    let bad_labels = dir.path().join("bad.lab");
    std::fs::write(&bad_labels, "0.0 0.5 QQ\n").unwrap();
    let out = dir.path().join("o.tsv");
    let cases: Vec<Vec<String>> = vec![
        vec![
            "cues".into(),
            text.display().to_string(),
            "-o".into(),
            out.display().to_string(),
        ],
        vec![
            "cues".into(),
            a.display().to_string(),
            "--phones".into(),
            bad_labels.display().to_string(),
            "-o".into(),
            out.display().to_string(),
        ],
        vec![
            "cues".into(),
            a.display().to_string(),
            "--extended-shapes".into(),
            "GQ".into(),
        ],
        vec![
            "cues".into(),
            a.display().to_string(),
            "--model".into(),
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("models/avpm.model")
                .display()
                .to_string(),
        ],
        vec![
            "tracks".into(),
            a.display().to_string(),
            "-o".into(),
            dir.path().join("t.txt").display().to_string(),
        ],
    ];
    for args in cases {
        let o = bin().args(&args).output().unwrap();
        assert!(!o.status.success(), "{args:?} accepted");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("error"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists());
    }
    let (ok, lines, err) = stream_lines(b"", &[]);
    assert!(!ok && lines.is_empty() && err.contains("no audio"), "{err}");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .collect();
    assert_eq!(left.len(), 2, "{left:?}"); // x.wav and bad.lab only
}

#[test]
fn rhubarbs_command_line_is_understood() {
    // The way Rhubarb's integrations call it: Rhubarb option names, input file last.
    let dir = tempfile::tempdir().unwrap();
    let dialog = dir.path().join("d.txt");
    std::fs::write(&dialog, "bin blue at s three again").unwrap();
    let out = dir.path().join("o.json");
    let a = audio("bbas3a");
    let o = bin()
        .arg("cues")
        .args([
            "--machineReadable",
            "-r",
            "phonetic",
            "--exportFormat",
            "json",
        ])
        .args(["--extendedShapes", "GX", "-d"])
        .arg(&dialog)
        .arg("-o")
        .arg(&out)
        .arg(&a)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let shapes: Vec<&str> = v["mouthCues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["value"].as_str().unwrap())
        .collect();
    assert!(!shapes.contains(&"H"), "H is not in GX: {shapes:?}");
    let events: Vec<serde_json::Value> = String::from_utf8_lossy(&o.stderr)
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON event a line"))
        .collect();
    let kinds: Vec<&str> = events.iter().map(|e| e["type"].as_str().unwrap()).collect();
    assert_eq!(kinds.first(), Some(&"start"));
    assert_eq!(kinds.last(), Some(&"success"));
    assert!(events.iter().all(|e| e["log"]["message"].is_string()));
    // A failure is reported as an event, then the exit is non-zero.
    let o = bin()
        .args(["cues", "--machineReadable"])
        .arg(dir.path().join("missing.wav"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.lines()
            .any(|l| serde_json::from_str::<serde_json::Value>(l)
                .is_ok_and(|e| e["type"] == "failure")),
        "{err}"
    );
}
