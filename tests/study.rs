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

/// The address the in-process server is taken to be bound to: the Host the requests name.
const HOST: &str = "127.0.0.1:8080";

fn addr() -> std::net::SocketAddr {
    HOST.parse().unwrap()
}

fn router(study_dir: &Path, db: &Path, opts: ServeOptions) -> Router {
    StudyServer::open(study_dir, db, opts)
        .unwrap()
        .router(addr())
}

/// The router of the study in `dir` with default options, its answers in `dir/a.sqlite`.
fn default_router(dir: &Path) -> Router {
    router(dir, &dir.join("a.sqlite"), ServeOptions::default())
}

fn get(uri: &str, cookie: Option<&str>) -> Request<Body> {
    let mut r = Request::get(uri).header(header::HOST, HOST);
    if let Some(c) = cookie {
        r = r.header(header::COOKIE, c);
    }
    r.body(Body::empty()).unwrap()
}

fn post_form(uri: &str, cookie: Option<&str>, form: &str) -> Request<Body> {
    let mut r = Request::post(uri)
        .header(header::HOST, HOST)
        .header(header::CONTENT_TYPE, "application/x-www-form-urlencoded");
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

/// A new rater of the study in `dir` on its [`default_router`], shown a first clip: the router,
/// the rater's cookie, and the form that answers the clip with a 3, judged real.
async fn rater_shown_a_clip(dir: &Path) -> (Router, String, String) {
    let app = default_router(dir);
    let rater = new_rater(&app).await;
    let clip = next_clip(&app, &rater).await.unwrap();
    let form = format!("clip={clip}&score=3&judged=real");
    (app, rater, form)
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
    let o = common::study_make(
        &grid,
        &ids,
        &[models.join("avpm.model"), models.join("avam.model")],
        &study_dir,
    );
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
    let again = common::study_make(&grid, &ids, &[models.join("avpm.model")], &study_dir);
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
    let app = router(
        &study_dir,
        &db,
        ServeOptions {
            admin_token: Some("s3cret".into()),
            session_size: 4,
            ..Default::default()
        },
    );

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
        .header(header::HOST, HOST)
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
    for again in ["score=1&judged=synthesized", "score=5&judged=real"] {
        let form = format!("clip={first}&{again}");
        let r = send(&app, post_form("/answer", Some(a.as_str()), &form)).await;
        assert_eq!(r.status, StatusCode::SEE_OTHER, "{form}");
    }
    assert_eq!(answers(&db), before);

    // Malformed input, unknown clips, foreign values, no or forged rater: 4xx, nothing stored.
    let unanswered = manifest
        .clips
        .iter()
        .find(|c| !given.contains_key(&(a.clone(), c.name.clone())))
        .unwrap()
        .name
        .clone();
    let mut bad: Vec<(Option<&str>, String, StatusCode)> = [
        "&judged=real",
        "&score=0&judged=real",
        "&score=6&judged=real",
        "&score=3.5&judged=real",
        "&score=3&judged=maybe",
        "&score=3",
        "&score=3&score=4&judged=real",
        "&score=3&judged=real&rater=x",
    ]
    .iter()
    .map(|fields| {
        (
            Some(a.as_str()),
            format!("clip={unanswered}{fields}"),
            StatusCode::BAD_REQUEST,
        )
    })
    .collect();
    bad.extend([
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
    ]);
    for (cookie, form, want) in &bad {
        let r = send(&app, post_form("/answer", *cookie, form)).await;
        assert_eq!(r.status, *want, "{form}: {}", r.text());
        assert!(r.text().contains("class=\"err\""), "{form}: no message");
    }
    let not_form = Request::post("/answer")
        .header(header::HOST, HOST)
        .header(header::COOKIE, &a)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(format!(
            "{{\"clip\":\"{unanswered}\",\"score\":3}}"
        )))
        .unwrap();
    assert_eq!(send(&app, not_form).await.status, StatusCode::BAD_REQUEST);
    let not_utf8 = Request::post("/answer")
        .header(header::HOST, HOST)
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
    let o = common::study_report(&study_dir, &db, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut want: HashMap<String, ([usize; 5], usize, f64)> = HashMap::new();
    for ((_, clip), (score, real)) in &given {
        let c = &manifest.clip(clip).unwrap().condition;
        let e = want.entry(c.clone()).or_default();
        e.0[*score as usize - 1] += 1;
        e.1 += *real as usize;
        e.2 += *score as f64;
    }
    let mut rows = 0;
    for (line, condition, got) in common::table3_rows(&out) {
        let f: Vec<&str> = line.split(',').collect();
        let (counts, real, sum) = want.get(&condition).cloned().unwrap_or_default();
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
    write_manifest(
        dir,
        vec![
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
    );
}

/// Writes into `dir` the manifest of a study of the real mouth and the bundled AVAM on `clips`.
fn write_manifest(dir: &Path, clips: Vec<study::Clip>) {
    let m = Manifest {
        format: 1,
        seed: 1,
        conditions: vec!["ori".into(), "avam".into()],
        models: vec![("avam".into(), "models/avam.model".into())],
        clips,
    };
    std::fs::write(
        dir.join("manifest.json"),
        serde_json::to_string(&m).unwrap(),
    )
    .unwrap();
}

/// Runs `mouthsync study serve STUDY --db DB ARGS…` (the tests give it settings it refuses,
/// so it returns).
fn study_serve(study_dir: &Path, db: &Path, args: &[&str]) -> std::process::Output {
    bin()
        .args(["study", "serve"])
        .arg(study_dir)
        .arg("--db")
        .arg(db)
        .args(args)
        .output()
        .unwrap()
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
    let o = study_serve(dir.path(), &db, &["--addr", "127.0.0.1:0"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("is read-only") && err.contains("ro.sqlite"),
        "{err}"
    );
    // The report only reads, so a read-only database is fine for it.
    let r = common::study_report(dir.path(), &db, &dir.path().join("rep"));
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(String::from_utf8_lossy(&r.stdout).contains("0 answers from 0 raters"));
}

#[test]
fn a_non_loopback_address_needs_the_admin_token() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("a.sqlite");
    for (args, msg) in [
        (vec!["--addr", "0.0.0.0:0"], "--admin-token"),
        (vec!["--addr", "192.0.2.1:0"], "--admin-token"),
        // The Host check needs one address to compare with.
        (
            vec!["--addr", "0.0.0.0:0", "--admin-token", "t"],
            "not one address",
        ),
        (
            vec!["--addr", "[::]:0", "--admin-token", "t"],
            "not one address",
        ),
    ] {
        let o = study_serve(dir.path(), &db, &args);
        assert!(!o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(msg), "{args:?}: {err}");
        // Refused before anything is announced or created.
        assert!(!err.contains("serving"), "{args:?}: {err}");
        assert!(!db.exists(), "{args:?}: the database was created");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_locked_database_gives_a_clear_error_and_stores_nothing() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("answers.sqlite");
    let app = router(dir.path(), &db, ServeOptions::default());
    let rater = new_rater(&app).await;
    let clip = next_clip(&app, &rater).await.unwrap();
    // Another process holds the database (an exclusive transaction, as a second server or a
    // backup tool writing it would).
    let other = rusqlite::Connection::open(&db).unwrap();
    other.execute_batch("BEGIN EXCLUSIVE;").unwrap();
    let form = format!("clip={clip}&score=4&judged=real");
    let form = form.as_str();
    let r = send(&app, post_form("/answer", Some(rater.as_str()), form)).await;
    assert_eq!(r.status, StatusCode::INTERNAL_SERVER_ERROR, "{}", r.text());
    assert!(
        r.text().contains("is locked by another process"),
        "{}",
        r.text()
    );
    // A second server on the locked file is refused at start-up, by name.
    let o = study_serve(dir.path(), &db, &["--addr", "127.0.0.1:0"]);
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
    let app = router(dir.path(), &db, ServeOptions::default());
    let mut raters = Vec::new();
    for _ in 0..6 {
        raters.push(new_rater(&app).await);
    }
    // Every rater answers both clips as their pages show them, each answer sent twice, all
    // raters at once.
    for _ in 0..2 {
        let mut tasks = Vec::new();
        for (i, rater) in raters.iter().enumerate() {
            let clip = next_clip(&app, rater).await.unwrap();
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
        for t in tasks {
            assert_eq!(t.await.unwrap(), StatusCode::SEE_OTHER);
        }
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

/// A study directory of `n` utterances whose real clips are larger files than the synthesised
/// ones, as rendering makes them: (name, condition, file bytes) of each clip.
fn fake_study_sized(dir: &Path, n: usize) -> Vec<(String, String, Vec<u8>)> {
    std::fs::create_dir_all(dir.join("clips")).unwrap();
    let mut clips = Vec::new();
    let mut rng = study::SplitMix::new(3);
    for u in 0..n {
        for (condition, extra) in [("ori", 400), ("avam", 0)] {
            let name = format!("{condition:a<4}{u:06}");
            let len = 1000 + 10 * u + extra + rng.range(0, 50);
            let bytes: Vec<u8> = (0..len).map(|i| (i * 7 + u) as u8).collect();
            std::fs::write(study::clip_path(dir, &name), &bytes).unwrap();
            clips.push((name, condition.to_string(), bytes));
        }
    }
    write_manifest(
        dir,
        clips
            .iter()
            .enumerate()
            .map(|(k, (name, condition, _))| study::Clip {
                name: name.clone(),
                utterance: format!("u{}", k / 2),
                condition: condition.clone(),
            })
            .collect(),
    );
    clips
}

/// What chance allows the best threshold on `label`: the larger class's share plus two
/// standard errors of a proportion over the clips.
fn chance_bound(label: &[bool]) -> f64 {
    let n = label.len() as f64;
    let p = label.iter().filter(|&&l| l).count() as f64 / n;
    p.max(1.0 - p) + 2.0 * (0.25 / n).sqrt()
}

#[tokio::test]
async fn every_clip_is_served_at_one_size_with_nothing_that_tells_the_condition() {
    let dir = tempfile::tempdir().unwrap();
    let clips = fake_study_sized(dir.path(), 20);
    let files: Vec<u64> = clips.iter().map(|c| c.2.len() as u64).collect();
    let real: Vec<bool> = clips.iter().map(|c| c.1 == "ori").collect();
    // The study as rendering leaves it: the size alone tells every clip.
    assert_eq!(common::best_threshold_accuracy(&files, &real), 1.0);
    let app = default_router(dir.path());
    let rater = new_rater(&app).await;
    let mut served = Vec::new();
    for (name, _, bytes) in &clips {
        let r = send(
            &app,
            get(&format!("/clips/{name}.mp4"), Some(rater.as_str())),
        )
        .await;
        assert_eq!(r.status, StatusCode::OK);
        let len: u64 = r.headers[header::CONTENT_LENGTH]
            .to_str()
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(len, r.body.len() as u64);
        // The file, then a `free` box players skip.
        assert_eq!(&r.body[..bytes.len()], &bytes[..]);
        let pad = &r.body[bytes.len()..];
        assert!(pad.len() >= 8, "{name}");
        assert_eq!(
            u32::from_be_bytes(pad[..4].try_into().unwrap()) as usize,
            pad.len()
        );
        assert_eq!(&pad[4..8], b"free");
        for h in [header::ETAG, header::LAST_MODIFIED, header::DATE] {
            assert!(!r.headers.contains_key(&h), "{h}");
        }
        served.push(len);
        let whole = r.body.clone();
        // A range of the padded clip, with the padded length.
        let r = send(
            &app,
            Request::get(format!("/clips/{name}.mp4"))
                .header(header::HOST, HOST)
                .header(header::RANGE, "bytes=-4")
                .body(Body::empty())
                .unwrap(),
        )
        .await;
        assert_eq!(r.status, StatusCode::PARTIAL_CONTENT);
        assert_eq!(r.body, whole[whole.len() - 4..]);
        assert_eq!(
            r.headers[header::CONTENT_RANGE].to_str().unwrap(),
            format!("bytes {}-{}/{len}", len - 4, len - 1)
        );
    }
    assert!(served.iter().all(|&s| s == served[0]), "{served:?}");
    let acc = common::best_threshold_accuracy(&served, &real);
    assert!(
        acc <= chance_bound(&real),
        "size tells the condition: {acc}"
    );

    // Every clip's page is the same but for the clip's name and its place in the order.
    let mut pages = std::collections::HashSet::new();
    for k in 0..clips.len() {
        let name = next_clip(&app, &rater).await.unwrap();
        let html = send(&app, get("/next?go=1", Some(rater.as_str())))
            .await
            .text();
        let session = k / ServeOptions::default().session_size + 1;
        pages.insert(
            html.replace(&name, "NAME")
                .replace(&format!("Clip {} of", k + 1), "Clip K of")
                .replace(&format!("Session {session} of"), "Session S of"),
        );
        let form = format!("clip={name}&score=3&judged=real");
        let r = send(&app, post_form("/answer", Some(rater.as_str()), &form)).await;
        assert_eq!(r.status, StatusCode::SEE_OTHER);
    }
    assert_eq!(pages.len(), 1, "{pages:#?}");

    // `study make`'s padding gives the same common size on disk.
    let m = Manifest::load(dir.path()).unwrap();
    let size = study::make::equalise_sizes(dir.path(), &m.clips).unwrap();
    assert_eq!(size, served[0]);
    for (name, _, _) in &clips {
        let f = study::clip_path(dir.path(), name);
        assert_eq!(std::fs::metadata(&f).unwrap().len(), size);
    }
    // Sizes already equal are left as they are, and served as they are.
    assert_eq!(
        study::make::equalise_sizes(dir.path(), &m.clips).unwrap(),
        size
    );
    let app = router(
        dir.path(),
        &dir.path().join("b.sqlite"),
        ServeOptions::default(),
    );
    let rater = new_rater(&app).await;
    let r = send(
        &app,
        get(&format!("/clips/{}.mp4", clips[0].0), Some(rater.as_str())),
    )
    .await;
    assert_eq!(r.body.len() as u64, size);
}

#[tokio::test]
async fn a_request_naming_another_host_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let app = router(
        dir.path(),
        &dir.path().join("a.sqlite"),
        ServeOptions {
            admin_token: Some("t".into()),
            ..Default::default()
        },
    );
    let rater = new_rater(&app).await;
    let with_host = |method: &str, uri: &str, host: Option<&str>| {
        let mut r = Request::builder()
            .method(method)
            .uri(uri)
            .header(header::COOKIE, &rater)
            .header(header::CONTENT_TYPE, "application/x-www-form-urlencoded");
        if let Some(h) = host {
            r = r.header(header::HOST, h);
        }
        r.body(Body::from("clip=aaaaaaaaa1&score=3&judged=real"))
            .unwrap()
    };
    // A page elsewhere whose name was rebound to 127.0.0.1 sends its own name.
    for host in [
        Some("evil.example"),
        Some("evil.example:8080"),
        Some("127.0.0.1:9999"),
        Some("127.0.0.1"),
        Some("127.0.0.1:8080.evil.example"),
        None,
    ] {
        for (method, uri) in [
            ("GET", "/"),
            ("GET", "/next"),
            ("GET", "/results?token=t"),
            ("GET", "/clips/aaaaaaaaa1.mp4"),
            ("POST", "/start"),
            ("POST", "/answer"),
        ] {
            let r = send(&app, with_host(method, uri, host)).await;
            assert_eq!(
                r.status,
                StatusCode::MISDIRECTED_REQUEST,
                "{method} {uri} {host:?}"
            );
            assert!(!r.text().contains("answers from"), "{host:?}");
        }
    }
    // An absolute request target naming another host is refused too.
    let r = send(
        &app,
        with_host("GET", "http://evil.example/results?token=t", Some(HOST)),
    )
    .await;
    assert_eq!(r.status, StatusCode::MISDIRECTED_REQUEST);
    assert!(answers(&dir.path().join("a.sqlite")).is_empty());
    // The bound address, and localhost on a loopback one, in any case.
    for host in ["127.0.0.1:8080", "localhost:8080", "LocalHost:8080"] {
        let r = send(&app, with_host("GET", "/results?token=t", Some(host))).await;
        assert_eq!(r.status, StatusCode::OK, "{host}");
    }
    // localhost is not this machine's name for a non-loopback address.
    let lan: std::net::SocketAddr = "192.0.2.7:8000".parse().unwrap();
    let app = StudyServer::open(
        dir.path(),
        &dir.path().join("b.sqlite"),
        ServeOptions {
            admin_token: Some("t".into()),
            ..Default::default()
        },
    )
    .unwrap()
    .router(lan);
    for (host, want) in [
        ("192.0.2.7:8000", StatusCode::OK),
        ("localhost:8000", StatusCode::MISDIRECTED_REQUEST),
        ("127.0.0.1:8000", StatusCode::MISDIRECTED_REQUEST),
    ] {
        let r = send(&app, with_host("GET", "/", Some(host))).await;
        assert_eq!(r.status, want, "{host}");
    }
}

#[tokio::test]
async fn cross_origin_posts_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("a.sqlite");
    let (app, rater, form) = rater_shown_a_clip(dir.path()).await;
    let post = |uri: &str, header: (&str, &str)| {
        let mut r = post_form(uri, Some(rater.as_str()), &form);
        r.headers_mut().insert(
            axum::http::HeaderName::from_bytes(header.0.as_bytes()).unwrap(),
            header.1.parse().unwrap(),
        );
        r
    };
    for h in [
        ("origin", "http://evil.example"),
        ("origin", "http://127.0.0.1:9999"),
        ("origin", "https://127.0.0.1:8080"),
        ("origin", "null"),
        ("sec-fetch-site", "cross-site"),
        ("sec-fetch-site", "same-site"),
    ] {
        for uri in ["/answer", "/start"] {
            let r = send(&app, post(uri, h)).await;
            assert_eq!(r.status, StatusCode::FORBIDDEN, "{uri} {h:?}");
            assert!(!r.headers.contains_key(header::SET_COOKIE), "{uri} {h:?}");
        }
    }
    assert!(answers(&db).is_empty());
    let raters: i64 = rusqlite::Connection::open(&db)
        .unwrap()
        .query_row("SELECT COUNT(*) FROM raters", [], |r| r.get(0))
        .unwrap();
    assert_eq!(raters, 1, "a cross-origin /start made a rater");
    // The study's own page posting, as a browser sends it.
    let r = send(&app, post("/answer", ("origin", "http://127.0.0.1:8080"))).await;
    assert_eq!(r.status, StatusCode::SEE_OTHER, "{}", r.text());
    assert_eq!(answers(&db).len(), 1);
}

#[tokio::test]
async fn the_results_are_never_served_without_a_token() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let db = dir.path().join("a.sqlite");
    let (app, rater, form) = rater_shown_a_clip(dir.path()).await;
    send(&app, post_form("/answer", Some(rater.as_str()), &form)).await;
    for uri in ["/results", "/results?token=", "/results?token=x"] {
        let r = send(&app, get(uri, Some(rater.as_str()))).await;
        assert_eq!(r.status, StatusCode::FORBIDDEN, "{uri}");
        let t = r.text();
        assert!(t.contains("--admin-token"), "{t}");
        assert!(!t.contains("answers from") && !t.contains("Ori"), "{t}");
    }
    // With a token: only with it, by query or by header.
    let app = router(
        dir.path(),
        &db,
        ServeOptions {
            admin_token: Some("k3y".into()),
            ..Default::default()
        },
    );
    for uri in ["/results", "/results?token=k3", "/results?token=k3y2"] {
        let r = send(&app, get(uri, Some(rater.as_str()))).await;
        assert_eq!(r.status, StatusCode::UNAUTHORIZED, "{uri}");
        assert!(!r.text().contains("answers from"));
    }
    let r = send(&app, get("/results?token=k3y", None)).await;
    assert_eq!(r.status, StatusCode::OK);
    assert!(r.text().contains("from 1 rater"), "{}", r.text());
    assert_eq!(r.headers[header::CACHE_CONTROL], "no-store");
    let mut bearer = get("/results", None);
    bearer
        .headers_mut()
        .insert(header::AUTHORIZATION, "Bearer k3y".parse().unwrap());
    assert_eq!(send(&app, bearer).await.status, StatusCode::OK);
    // The CLI says so.
    let help = bin().args(["study", "serve", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(help.contains("does not serve /results at all"), "{help}");
}

#[tokio::test]
async fn every_response_carries_the_security_headers() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let app = default_router(dir.path());
    let rater = new_rater(&app).await;
    let mut misdirected = get("/", None);
    misdirected
        .headers_mut()
        .insert(header::HOST, "evil.example".parse().unwrap());
    let reqs = vec![
        ("/", get("/", None), "no-store"),
        ("/next", get("/next", Some(rater.as_str())), "no-store"),
        (
            "/clips",
            get("/clips/aaaaaaaaa1.mp4", Some(rater.as_str())),
            "private, max-age=3600",
        ),
        (
            "/style.css",
            get("/style.css", None),
            "private, max-age=3600",
        ),
        ("404", get("/nothing", None), "no-store"),
        ("/results", get("/results", None), "no-store"),
        ("/start", post_form("/start", None, ""), "no-store"),
        ("421", misdirected, "no-store"),
    ];
    for (what, req, cache) in reqs {
        let r = send(&app, req).await;
        let h = |k: &str| {
            r.headers
                .get(k)
                .and_then(|v| v.to_str().ok())
                .unwrap_or_else(|| panic!("{what}: no {k}"))
                .to_string()
        };
        assert_eq!(h("x-content-type-options"), "nosniff", "{what}");
        assert_eq!(h("x-frame-options"), "DENY", "{what}");
        assert_eq!(h("referrer-policy"), "same-origin", "{what}");
        assert_eq!(h("cross-origin-resource-policy"), "same-origin", "{what}");
        let csp = h("content-security-policy");
        for d in [
            "default-src 'none'",
            "frame-ancestors 'none'",
            "form-action 'self'",
        ] {
            assert!(csp.contains(d), "{what}: {csp}");
        }
        assert_eq!(h("cache-control"), cache, "{what}");
    }
    // The pages keep working under that policy: no inline style or script.
    let page = send(&app, get("/", None)).await.text();
    assert!(!page.contains("<style") && !page.contains("<script") && !page.contains("style="));
    assert!(page.contains("href=\"/style.css\""));
}

#[tokio::test]
async fn an_answer_counts_only_for_a_clip_shown_to_that_rater() {
    let dir = tempfile::tempdir().unwrap();
    fake_study_sized(dir.path(), 3);
    let db = dir.path().join("a.sqlite");
    let app = router(dir.path(), &db, ServeOptions::default());
    let a = new_rater(&app).await;
    let b = new_rater(&app).await;
    let shown_a = next_clip(&app, &a).await.unwrap();
    let m = Manifest::load(dir.path()).unwrap();
    // B answers A's clip, and one no page showed, without seeing either.
    let never = m
        .clips
        .iter()
        .find(|c| c.name != shown_a)
        .unwrap()
        .name
        .clone();
    for clip in [&shown_a, &never] {
        let form = format!("clip={clip}&score=5&judged=real");
        let r = send(&app, post_form("/answer", Some(b.as_str()), &form)).await;
        assert_eq!(r.status, StatusCode::CONFLICT, "{}", r.text());
        assert!(r.text().contains("not been shown to you"));
    }
    let r = send(
        &app,
        post_form(
            "/answer",
            Some(a.as_str()),
            &format!("clip={never}&score=5&judged=real"),
        ),
    )
    .await;
    assert_eq!(r.status, StatusCode::CONFLICT);
    assert!(answers(&db).is_empty());
    // A answers the clip A was shown; a repeat of it is still the old answer, not a refusal.
    for score in [2, 4] {
        let form = format!("clip={shown_a}&score={score}&judged=real");
        let r = send(&app, post_form("/answer", Some(a.as_str()), &form)).await;
        assert_eq!(r.status, StatusCode::SEE_OTHER);
    }
    let stored = answers(&db);
    assert_eq!(stored.len(), 1);
    assert_eq!(
        (stored[0].clip.as_str(), stored[0].score),
        (shown_a.as_str(), 2)
    );
}

#[tokio::test]
async fn links_under_clips_are_not_followed() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let clip = study::clip_path(dir.path(), "aaaaaaaaa1");
    // A link in the study from the start: the study is refused, by name.
    std::fs::remove_file(&clip).unwrap();
    std::os::unix::fs::symlink(dir.path().join("manifest.json"), &clip).unwrap();
    let e = StudyServer::open(
        dir.path(),
        &dir.path().join("a.sqlite"),
        ServeOptions::default(),
    )
    .err()
    .expect("a linked clip must be refused");
    assert!(e.to_string().contains("symbolic link"), "{e}");
    assert!(!dir.path().join("a.sqlite").exists());
    // A link put there while serving: not followed.
    std::fs::remove_file(&clip).unwrap();
    std::fs::write(&clip, b"not really an mp4").unwrap();
    let app = default_router(dir.path());
    let rater = new_rater(&app).await;
    std::fs::remove_file(&clip).unwrap();
    std::os::unix::fs::symlink(dir.path().join("manifest.json"), &clip).unwrap();
    let r = send(&app, get("/clips/aaaaaaaaa1.mp4", Some(rater.as_str()))).await;
    assert_eq!(r.status, StatusCode::INTERNAL_SERVER_ERROR);
    assert!(
        !r.text().contains("avam") && !r.text().contains("utterance"),
        "{}",
        r.text()
    );
}

#[tokio::test]
async fn a_missing_clip_does_not_show_a_server_path() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let app = default_router(dir.path());
    let rater = new_rater(&app).await;
    std::fs::remove_file(study::clip_path(dir.path(), "aaaaaaaaa1")).unwrap();
    let r = send(&app, get("/clips/aaaaaaaaa1.mp4", Some(rater.as_str()))).await;
    assert_eq!(r.status, StatusCode::INTERNAL_SERVER_ERROR);
    let t = r.text();
    assert!(t.contains("class=\"err\""), "{t}");
    let root = dir.path().to_string_lossy().to_string();
    for leak in [root.as_str(), "/tmp", "clips/", "No such file", "os error"] {
        assert!(!t.contains(leak), "{leak}: {t}");
    }
}

/// Sends `head` on a fresh connection and reads until the server closes it (or `wait` passes):
/// what came back, and whether the server closed the connection.
async fn talk(
    addr: std::net::SocketAddr,
    head: &[u8],
    wait: std::time::Duration,
) -> (String, bool) {
    let head = head.to_vec();
    tokio::task::spawn_blocking(move || {
        use std::io::{Read, Write};
        let mut s = std::net::TcpStream::connect(addr).unwrap();
        s.write_all(&head).unwrap();
        let deadline = std::time::Instant::now() + wait;
        let mut got = Vec::new();
        let mut buf = [0u8; 4096];
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            if left.is_zero() {
                return (String::from_utf8_lossy(&got).into_owned(), false);
            }
            s.set_read_timeout(Some(left)).unwrap();
            match s.read(&mut buf) {
                Ok(0) => return (String::from_utf8_lossy(&got).into_owned(), true),
                Ok(n) => got.extend_from_slice(&buf[..n]),
                Err(e)
                    if matches!(
                        e.kind(),
                        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                    ) =>
                {
                    return (String::from_utf8_lossy(&got).into_owned(), false)
                }
                Err(_) => return (String::from_utf8_lossy(&got).into_owned(), true),
            }
        }
    })
    .await
    .unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_slow_to_send_its_request_is_cut_off() {
    let dir = tempfile::tempdir().unwrap();
    fake_study(dir.path());
    let opts = ServeOptions {
        header_timeout: std::time::Duration::from_millis(500),
        request_timeout: std::time::Duration::from_millis(500),
        ..Default::default()
    };
    let listener = mouthsync::study::serve::bind("127.0.0.1:0".parse().unwrap(), &opts)
        .await
        .unwrap();
    let at = listener.local_addr().unwrap();
    let server = StudyServer::open(dir.path(), &dir.path().join("a.sqlite"), opts).unwrap();
    tokio::spawn(mouthsync::study::serve::run(server, listener));
    // A whole request is answered over the socket (and its Host checked there too).
    let (reply, _) = talk(
        at,
        format!("GET / HTTP/1.1\r\nHost: {at}\r\nConnection: close\r\n\r\n").as_bytes(),
        std::time::Duration::from_secs(5),
    )
    .await;
    assert!(reply.starts_with("HTTP/1.1 200"), "{reply}");
    assert!(
        reply.to_ascii_lowercase().contains("x-frame-options: deny"),
        "{reply}"
    );
    let (reply, _) = talk(
        at,
        b"GET / HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n",
        std::time::Duration::from_secs(5),
    )
    .await;
    assert!(reply.starts_with("HTTP/1.1 421"), "{reply}");
    // Half a header, then nothing: the connection is closed soon after the timeout.
    let (_, took) = closed_within_5_s(
        at,
        format!("GET / HTTP/1.1\r\nHost: {at}\r\nX-Slow: ").as_bytes(),
        "a slow client kept its connection for 5 s",
    )
    .await;
    assert!(took < std::time::Duration::from_secs(3), "{took:?}");
    // A kept-alive connection that sends nothing more is closed as well.
    let (reply, took) = closed_within_5_s(
        at,
        format!("GET / HTTP/1.1\r\nHost: {at}\r\n\r\n").as_bytes(),
        "an idle kept-alive connection stayed open for 5 s",
    )
    .await;
    assert!(reply.starts_with("HTTP/1.1 200"), "{reply}");
    assert!(took < std::time::Duration::from_secs(3), "{took:?}");
    // Whole headers, then a body that never comes: 408, and the connection closed.
    let (reply, took) = closed_within_5_s(
        at,
        format!(
            "POST /answer HTTP/1.1\r\nHost: {at}\r\nContent-Type: application/x-www-form-urlencoded\r\n\
             Content-Length: 100\r\n\r\nx="
        )
        .as_bytes(),
        "a slow body kept its connection for 5 s",
    )
    .await;
    assert!(reply.starts_with("HTTP/1.1 408"), "{reply}");
    assert!(took < std::time::Duration::from_secs(3), "{took:?}");
}

/// [`talk`]s `head` with 5 s to wait, asserting that the server closed the connection
/// (`kept_open` says what it was if not): what came back, and how long the talk took.
async fn closed_within_5_s(
    addr: std::net::SocketAddr,
    head: &[u8],
    kept_open: &str,
) -> (String, std::time::Duration) {
    let t0 = std::time::Instant::now();
    let (reply, closed) = talk(addr, head, std::time::Duration::from_secs(5)).await;
    assert!(closed, "{kept_open}");
    (reply, t0.elapsed())
}
