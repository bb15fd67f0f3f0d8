//! The viewer study end to end: `study make` on two held-out GRID utterances and two models,
//! the rater pages driven in-process through the axum router (no browser, no socket), and
//! `study report` over exactly the answers given.

mod common;

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use axum::Router;
use http_body_util::BodyExt;
use mouthsync::study::db::{Answer, StudyDb};
use mouthsync::study::serve::{ServeOptions, StudyServer};
use mouthsync::study::{self, Manifest, StudyError};
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;
use tower::ServiceExt;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mouthsync"))
}

struct Reply {
    status: StatusCode,
    headers: axum::http::HeaderMap,
    body: Vec<u8>,
}

impl Reply {
    fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
    fn location(&self) -> Option<&str> {
        self.headers
            .get(header::LOCATION)
            .and_then(|v| v.to_str().ok())
    }
}

async fn send(app: &Router, req: Request<Body>) -> Reply {
    let resp = app.clone().oneshot(req).await.unwrap();
    let status = resp.status();
    let headers = resp.headers().clone();
    let body = resp
        .into_body()
        .collect()
        .await
        .unwrap()
        .to_bytes()
        .to_vec();
    Reply {
        status,
        headers,
        body,
    }
}

fn get(uri: &str, cookie: Option<&str>) -> Request<Body> {
    let mut r = Request::get(uri);
    if let Some(c) = cookie {
        r = r.header(header::COOKIE, c);
    }
    r.body(Body::empty()).unwrap()
}

fn post_form(uri: &str, cookie: Option<&str>, form: &str) -> Request<Body> {
    let mut r =
        Request::post(uri).header(header::CONTENT_TYPE, "application/x-www-form-urlencoded");
    if let Some(c) = cookie {
        r = r.header(header::COOKIE, c);
    }
    r.body(Body::from(form.to_string())).unwrap()
}

/// A new rater: the cookie (`name=id`) the start page sets.
async fn new_rater(app: &Router) -> String {
    let r = send(app, post_form("/start", None, "")).await;
    assert_eq!(r.status, StatusCode::SEE_OTHER, "{}", r.text());
    assert_eq!(r.location(), Some("/next"));
    let c = r.headers[header::SET_COOKIE].to_str().unwrap();
    assert!(
        c.contains("HttpOnly") && c.contains("SameSite=Strict"),
        "{c}"
    );
    c.split(';').next().unwrap().to_string()
}

/// The clip the rater's next page shows (passing a break page if one comes).
async fn next_clip(app: &Router, cookie: &str) -> Option<String> {
    let mut r = send(app, get("/next", Some(cookie))).await;
    assert_eq!(r.status, StatusCode::OK);
    if r.text().contains("<h1>Break</h1>") {
        r = send(app, get("/next?go=1", Some(cookie))).await;
    }
    let t = r.text();
    let start = t.find("src=\"/clips/")? + "src=\"/clips/".len();
    let end = start + t[start..].find(".mp4")?;
    assert!(t.contains("name=\"score\"") && t.contains("name=\"judged\""));
    Some(t[start..end].to_string())
}

fn answers(db: &Path) -> Vec<Answer> {
    StudyDb::open_read_only(db).unwrap().answers().unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn study_make_serve_report_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let grid = common::grid();
    let ids = dir.path().join("ids.txt");
    // Held-out utterances (the dev split).
    std::fs::write(&ids, "bbas3a\nbbbm2p\n").unwrap();
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let study_dir = dir.path().join("study");
    let o = bin()
        .args(["study", "make", "--corpus"])
        .arg(&grid)
        .arg("--ids")
        .arg(&ids)
        .arg("--models")
        .arg(models.join("avpm.model"))
        .arg(models.join("avam.model"))
        .arg("-o")
        .arg(&study_dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest = Manifest::load(&study_dir).unwrap();
    assert_eq!(manifest.conditions, ["ori", "avpm", "avam"]);
    assert_eq!(manifest.clips.len(), 6);
    for c in &manifest.clips {
        assert!(study::is_clip_name(&c.name), "{}", c.name);
        assert!(!c.name.contains(&c.utterance) && !c.name.contains(&c.condition));
        let v = mouthsync_video::decode_mp4(&study::clip_path(&study_dir, &c.name)).unwrap();
        let secs = mouthsync_audio::decode_file(&grid.join(format!("audio/{}.flac", c.utterance)))
            .unwrap()
            .duration_secs();
        assert!((v.frames.len() as f64 - secs * 25.0).abs() <= 1.0, "{c:?}");
    }
    // The clip list is everything a study directory shows besides the manifest.
    let listed: Vec<_> = std::fs::read_dir(study_dir.join("clips"))
        .unwrap()
        .collect();
    assert_eq!(listed.len(), 6);
    // A second make into the same directory is refused rather than mixing two studies.
    let again = bin()
        .args(["study", "make", "--corpus"])
        .arg(&grid)
        .arg("--ids")
        .arg(&ids)
        .arg("--models")
        .arg(models.join("avpm.model"))
        .arg("-o")
        .arg(&study_dir)
        .output()
        .unwrap();
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("already holds a study"));

    // The automatic observer on the same clips: one row per (reference, system), every
    // utterance held out once.
    let obs = dir.path().join("observer");
    let o = bin()
        .args(["study", "observe"])
        .arg(&study_dir)
        .arg("--corpus")
        .arg(&grid)
        .args(["--folds", "2", "-o"])
        .arg(&obs)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(obs.join("observer.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let pairs: Vec<(&str, &str)> = rows.iter().map(|r| (r[0], r[1])).collect();
    assert_eq!(
        pairs,
        [
            ("video", "Ori"),
            ("video", "AVPM"),
            ("video", "AVAM"),
            ("ori", "AVPM"),
            ("ori", "AVAM")
        ]
    );
    for r in &rows {
        assert_eq!((r[2], r[7]), ("2", "2"), "{r:?}");
    }
    assert!(std::fs::read_to_string(obs.join("observer.md"))
        .unwrap()
        .contains("| AVAM | 2 |"));
    for (args, msg) in [
        (vec!["--real", "video"], "need --corpus"),
        (
            vec!["--real", "ori", "--folds", "3"],
            "at most as many utterances",
        ),
        (
            vec!["--real", "ori", "--per-channel", "100000"],
            "eigenlip coefficients",
        ),
    ] {
        let o = bin()
            .args(["study", "observe"])
            .arg(&study_dir)
            .args(&args)
            .arg("-o")
            .arg(dir.path().join("unused"))
            .output()
            .unwrap();
        assert!(!o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(msg), "{args:?}: {err}");
    }
    assert!(!dir.path().join("unused").exists());

    let db = dir.path().join("answers.sqlite");
    let app = StudyServer::open(
        &study_dir,
        &db,
        ServeOptions {
            admin_token: Some("s3cret".into()),
            session_size: 4,
        },
    )
    .unwrap()
    .router();

    let home = send(&app, get("/", None)).await;
    assert_eq!(home.status, StatusCode::OK);
    assert!(home.text().contains("6 short clips") && home.text().contains("action=\"/start\""));
    assert!(!home.text().contains("bbas3a") && !home.text().contains("avam"));

    let a = new_rater(&app).await;
    let b = new_rater(&app).await;
    assert_ne!(a, b);
    // The start page recognises a returning rater.
    assert!(send(&app, get("/", Some(a.as_str())))
        .await
        .text()
        .contains("Continue"));

    // The clip as the browser fetches it: whole, and by range.
    let first = next_clip(&app, &a).await.unwrap();
    let file = std::fs::read(study::clip_path(&study_dir, &first)).unwrap();
    let r = send(&app, get(&format!("/clips/{first}.mp4"), Some(a.as_str()))).await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.headers[header::CONTENT_TYPE], "video/mp4");
    assert_eq!(r.body, file);
    let ranged = Request::get(format!("/clips/{first}.mp4"))
        .header(header::RANGE, "bytes=10-19")
        .body(Body::empty())
        .unwrap();
    let r = send(&app, ranged).await;
    assert_eq!(r.status, StatusCode::PARTIAL_CONTENT);
    assert_eq!(r.body, file[10..20]);
    assert_eq!(
        r.headers[header::CONTENT_RANGE].to_str().unwrap(),
        format!("bytes 10-19/{}", file.len())
    );

    // Interleaved answers: A five (past the session of four), B three.
    let mut given: HashMap<(String, String), (u8, bool)> = HashMap::new();
    let plan = [(&a, 5usize), (&b, 3usize)];
    let mut left: HashMap<&String, usize> = plan.iter().map(|(r, n)| (*r, *n)).collect();
    let mut j = 0usize;
    while left.values().any(|&n| n > 0) {
        for (rater, _) in plan {
            if left[rater] == 0 {
                continue;
            }
            let clip = next_clip(&app, rater).await.unwrap();
            let score = (j % 5) as u8 + 1;
            let real = j.is_multiple_of(3);
            let form = format!(
                "clip={clip}&score={score}&judged={}",
                if real { "real" } else { "synthesized" }
            );
            let r = send(&app, post_form("/answer", Some(rater.as_str()), &form)).await;
            assert_eq!(r.status, StatusCode::SEE_OTHER, "{}", r.text());
            assert_eq!(r.location(), Some("/next"));
            given.insert((rater.to_string(), clip), (score, real));
            *left.get_mut(rater).unwrap() -= 1;
            j += 1;
        }
    }
    assert_eq!(answers(&db).len(), 8);
    // A's fifth answer came after the break: session 2.
    let rater_a = a.split('=').nth(1).unwrap();
    let sessions: Vec<u32> = answers(&db)
        .iter()
        .filter(|x| x.rater == rater_a)
        .map(|x| x.session)
        .collect();
    assert_eq!(
        sessions.iter().filter(|&&s| s == 2).count(),
        1,
        "{sessions:?}"
    );

    // A second answer to the same clip (a replay, a double click) changes nothing.
    let before = answers(&db);
    let r = send(
        &app,
        post_form(
            "/answer",
            Some(a.as_str()),
            &format!("clip={first}&score=1&judged=synthesized"),
        ),
    )
    .await;
    assert_eq!(r.status, StatusCode::SEE_OTHER);
    let r = send(
        &app,
        post_form(
            "/answer",
            Some(a.as_str()),
            &format!("clip={first}&score=5&judged=real"),
        ),
    )
    .await;
    assert_eq!(r.status, StatusCode::SEE_OTHER);
    assert_eq!(answers(&db), before);

    // Malformed input, unknown clips, foreign values, no or forged rater: 4xx, nothing stored.
    let unanswered = manifest
        .clips
        .iter()
        .find(|c| !given.contains_key(&(a.clone(), c.name.clone())))
        .unwrap()
        .name
        .clone();
    let bad: Vec<(Option<&str>, String, StatusCode)> = vec![
        (
            Some(a.as_str()),
            format!("clip={unanswered}&judged=real"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=0&judged=real"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=6&judged=real"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=3.5&judged=real"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=3&judged=maybe"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=3"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=3&score=4&judged=real"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            format!("clip={unanswered}&score=3&judged=real&rater=x"),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            "score=3&judged=real".into(),
            StatusCode::BAD_REQUEST,
        ),
        (
            Some(a.as_str()),
            "clip=zzzzzzzzzz&score=3&judged=real".into(),
            StatusCode::NOT_FOUND,
        ),
        (
            Some(a.as_str()),
            "clip=..%2Fmanifest&score=3&judged=real".into(),
            StatusCode::NOT_FOUND,
        ),
        (
            None,
            format!("clip={unanswered}&score=3&judged=real"),
            StatusCode::FORBIDDEN,
        ),
        (
            Some("mouthsync_rater=0123456789abcdef0123456789abcdef"),
            format!("clip={unanswered}&score=3&judged=real"),
            StatusCode::FORBIDDEN,
        ),
    ];
    for (cookie, form, want) in &bad {
        let r = send(&app, post_form("/answer", *cookie, form)).await;
        assert_eq!(r.status, *want, "{form}: {}", r.text());
        assert!(r.text().contains("class=\"err\""), "{form}: no message");
    }
    let not_form = Request::post("/answer")
        .header(header::COOKIE, &a)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(format!(
            "{{\"clip\":\"{unanswered}\",\"score\":3}}"
        )))
        .unwrap();
    assert_eq!(send(&app, not_form).await.status, StatusCode::BAD_REQUEST);
    let not_utf8 = Request::post("/answer")
        .header(header::COOKIE, &a)
        .header(header::CONTENT_TYPE, "application/x-www-form-urlencoded")
        .body(Body::from(vec![b'c', b'l', b'i', b'p', b'=', 0xff, 0xfe]))
        .unwrap();
    assert!(send(&app, not_utf8).await.status.is_client_error());
    assert_eq!(answers(&db), before);
    // The manifest and other files are never served.
    for uri in [
        "/clips/zzzzzzzzzz.mp4",
        "/clips/manifest.json",
        "/clips/..%2Fmanifest.json",
        "/manifest.json",
    ] {
        let r = send(&app, get(uri, Some(a.as_str()))).await;
        assert_eq!(r.status, StatusCode::NOT_FOUND, "{uri}");
        assert!(!r.text().contains("avam"), "{uri}");
    }

    // The results page needs the token.
    assert_eq!(
        send(&app, get("/results", None)).await.status,
        StatusCode::UNAUTHORIZED
    );
    assert_eq!(
        send(&app, get("/results?token=wrong", None)).await.status,
        StatusCode::UNAUTHORIZED
    );
    let r = send(&app, get("/results?token=s3cret", None)).await;
    assert_eq!(r.status, StatusCode::OK);
    assert!(r.text().contains("8 answers from 2 raters"), "{}", r.text());

    // The report shows exactly those answers.
    let out = dir.path().join("report");
    let o = bin()
        .args(["study", "report"])
        .arg(&study_dir)
        .arg("--db")
        .arg(&db)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut want: HashMap<String, ([usize; 5], usize, f64)> = HashMap::new();
    for ((_, clip), (score, real)) in &given {
        let c = &manifest.clip(clip).unwrap().condition;
        let e = want.entry(c.clone()).or_default();
        e.0[*score as usize - 1] += 1;
        e.1 += *real as usize;
        e.2 += *score as f64;
    }
    let csv = std::fs::read_to_string(out.join("table3.csv")).unwrap();
    let mut rows = 0;
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (counts, real, sum) = want.get(f[0]).cloned().unwrap_or_default();
        let got: Vec<usize> = f[1..6].iter().map(|x| x.parse().unwrap()).collect();
        assert_eq!(got, counts, "{line}");
        let n: usize = counts.iter().sum();
        assert_eq!(f[6].parse::<usize>().unwrap(), n, "{line}");
        if n > 0 {
            let mos: f64 = f[7].parse().unwrap();
            assert!((mos - sum / n as f64).abs() < 1e-3, "{line}");
        } else {
            assert_eq!(f[7], "", "{line}");
        }
        assert_eq!(f[10].parse::<usize>().unwrap(), real, "{line}");
        rows += 1;
    }
    assert_eq!(rows, 3);
    let cir = std::fs::read_to_string(out.join("cir.csv")).unwrap();
    let total: usize = cir
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap().parse::<usize>().unwrap())
        .sum();
    assert_eq!(total, 8);
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("8 answers from 2 raters") && md.contains("| Ori |"),
        "{md}"
    );
    let png = image::open(out.join("cir_boxplot.png")).unwrap();
    assert!(png.width() > 200);
}

/// A study directory without rendering: the server never decodes the clips.
fn fake_study(dir: &Path) {
    std::fs::create_dir_all(dir.join("clips")).unwrap();
    let clips = ["aaaaaaaaa1", "bbbbbbbbb2"];
    for c in clips {
        std::fs::write(study::clip_path(dir, c), b"not really an mp4").unwrap();
    }
    let m = Manifest {
        format: 1,
        seed: 1,
        conditions: vec!["ori".into(), "avam".into()],
        models: vec![("avam".into(), "models/avam.model".into())],
        clips: vec![
            study::Clip {
                name: clips[0].into(),
                utterance: "u1".into(),
                condition: "ori".into(),
            },
            study::Clip {
                name: clips[1].into(),
                utterance: "u1".into(),
                condition: "avam".into(),
            },
        ],
    };
    std::fs::write(
        dir.join("manifest.json"),
        serde_json::to_string(&m).unwrap(),
    )
    .unwrap();
}

#[test]
fn a_read_only_database_is_refused_with_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("ro.sqlite");
    drop(StudyDb::open(&db).unwrap());
    let mut p = std::fs::metadata(&db).unwrap().permissions();
    p.set_readonly(true);
    std::fs::set_permissions(&db, p).unwrap();
    let e = StudyServer::open(dir.path(), &db, ServeOptions::default())
        .err()
        .expect("a read-only database must be refused");
    assert!(matches!(e, StudyError::ReadOnlyDb { .. }), "{e}");
    let o = bin()
        .args(["study", "serve"])
        .arg(dir.path())
        .arg("--db")
        .arg(&db)
        .args(["--addr", "127.0.0.1:0"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("is read-only") && err.contains("ro.sqlite"),
        "{err}"
    );
    // The report only reads, so a read-only database is fine for it.
    let r = bin()
        .args(["study", "report"])
        .arg(dir.path())
        .arg("--db")
        .arg(&db)
        .arg("-o")
        .arg(dir.path().join("rep"))
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stdout).contains("0 answers from 0 raters"));
}

#[test]
fn a_non_loopback_address_needs_the_admin_token() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let o = bin()
        .args(["study", "serve"])
        .arg(dir.path())
        .arg("--db")
        .arg(dir.path().join("a.sqlite"))
        .args(["--addr", "0.0.0.0:0"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--admin-token"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_locked_database_gives_a_clear_error_and_stores_nothing() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("answers.sqlite");
    let app = StudyServer::open(dir.path(), &db, ServeOptions::default())
        .unwrap()
        .router();
    let rater = new_rater(&app).await;
    // Another process holds the database (an exclusive transaction, as a second server or a
    // backup tool writing it would).
    let other = rusqlite::Connection::open(&db).unwrap();
    other.execute_batch("BEGIN EXCLUSIVE;").unwrap();
    let form = "clip=aaaaaaaaa1&score=4&judged=real";
    let r = send(&app, post_form("/answer", Some(rater.as_str()), form)).await;
    assert_eq!(r.status, StatusCode::INTERNAL_SERVER_ERROR, "{}", r.text());
    assert!(
        r.text().contains("is locked by another process"),
        "{}",
        r.text()
    );
    // A second server on the locked file is refused at start-up, by name.
    let o = bin()
        .args(["study", "serve"])
        .arg(dir.path())
        .arg("--db")
        .arg(&db)
        .args(["--addr", "127.0.0.1:0"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("is locked") && err.contains("answers.sqlite"),
        "{err}"
    );
    other.execute_batch("COMMIT;").unwrap();
    drop(other);
    assert!(answers(&db).is_empty());
    // Once the lock is gone the same answer goes through, once.
    let r = send(&app, post_form("/answer", Some(rater.as_str()), form)).await;
    assert_eq!(r.status, StatusCode::SEE_OTHER, "{}", r.text());
    let stored = answers(&db);
    assert_eq!(stored.len(), 1);
    assert_eq!((stored[0].score, stored[0].judged_real), (4, true));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn raters_answering_at_the_same_time_all_count_once() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("answers.sqlite");
    let app = StudyServer::open(dir.path(), &db, ServeOptions::default())
        .unwrap()
        .router();
    let mut raters = Vec::new();
    for _ in 0..6 {
        raters.push(new_rater(&app).await);
    }
    // Every rater answers both clips, each answer sent twice, all at once.
    let mut tasks = Vec::new();
    for (i, rater) in raters.iter().enumerate() {
        for clip in ["aaaaaaaaa1", "bbbbbbbbb2"] {
            for _ in 0..2 {
                let (app, rater) = (app.clone(), rater.clone());
                let form = format!("clip={clip}&score={}&judged=real", i % 5 + 1);
                tasks.push(tokio::spawn(async move {
                    send(&app, post_form("/answer", Some(rater.as_str()), &form))
                        .await
                        .status
                }));
            }
        }
    }
    for t in tasks {
        assert_eq!(t.await.unwrap(), StatusCode::SEE_OTHER);
    }
    let stored = answers(&db);
    assert_eq!(stored.len(), 12);
    for (i, rater) in raters.iter().enumerate() {
        let id = rater.split('=').nth(1).unwrap();
        let mine: Vec<_> = stored.iter().filter(|a| a.rater == id).collect();
        assert_eq!(mine.len(), 2);
        assert!(mine.iter().all(|a| a.score as usize == i % 5 + 1));
    }
}
