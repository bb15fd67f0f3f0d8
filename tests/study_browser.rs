//! The viewer study in a real browser: headless Chromium driven through chromedriver
//! (WebDriver, by fantoccini) against the study server on a loopback port. A rater starts,
//! plays a clip, answers, leaves, comes back and resumes, answers more, and `study report`
//! then counts exactly those answers. The same browser then opens the study under another
//! site's name rebound to 127.0.0.1 (refused, 421) and submits a form of another origin to it
//! (refused, 403, nothing stored).
//!
//! Needs Debian's `chromium` and `chromium-driver` (.ci/run installs them); `CHROMIUM` and
//! `CHROMEDRIVER` override the paths.

mod common;

use fantoccini::{Client, ClientBuilder, Locator};
use mouthsync::study::db::StudyDb;
use mouthsync::study::serve::{ServeOptions, StudyServer};
use mouthsync::study::Manifest;
use std::collections::HashMap;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn tool(var: &str, default: &str, package: &str) -> PathBuf {
    let p = std::env::var_os(var).map_or_else(|| PathBuf::from(default), PathBuf::from);
    assert!(
        p.is_file(),
        "{} not found: this test needs a real browser; install Debian's `{package}` \
         (apt-get install -y chromium chromium-driver) or set {var}",
        p.display()
    );
    p
}

/// chromedriver in a process group of its own, which it and the browser it starts are ended
/// with when the test ends (also on failure).
struct Driver(Child);

impl Drop for Driver {
    fn drop(&mut self) {
        // SAFETY: kill(2) on our own child's process group; no memory is involved.
        unsafe {
            libc::kill(-(self.0.id() as libc::pid_t), libc::SIGKILL);
        }
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// The browser and its driver (`tool` checked both are there).
struct Browser {
    chromium: PathBuf,
    chromedriver: PathBuf,
}

async fn start_browser(b: &Browser, profile: &Path) -> (Driver, Client) {
    let Browser {
        chromium,
        chromedriver,
    } = b;
    let port = free_port();
    let driver = Driver(
        Command::new(chromedriver)
            .arg(format!("--port={port}"))
            .process_group(0)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {}: {e}", chromedriver.display())),
    );
    let caps = serde_json::json!({
        "browserName": "chrome",
        "goog:chromeOptions": {
            "binary": chromium,
            "args": [
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--autoplay-policy=no-user-gesture-required",
                "--window-size=900,1000",
                // A name of another site that resolves to this machine, as DNS rebinding makes it.
                "--host-resolver-rules=MAP rebound.test 127.0.0.1",
                format!("--user-data-dir={}", profile.display()),
            ],
        },
    });
    let caps = match caps {
        serde_json::Value::Object(m) => m,
        _ => unreachable!(),
    };
    let url = format!("http://127.0.0.1:{port}");
    let t0 = Instant::now();
    loop {
        let conn = hyper_util::client::legacy::connect::HttpConnector::new();
        match ClientBuilder::new(conn)
            .capabilities(caps.clone())
            .connect(&url)
            .await
        {
            Ok(c) => return (driver, c),
            Err(e) if t0.elapsed() < Duration::from_secs(20) => {
                let _ = e;
                tokio::time::sleep(Duration::from_millis(200)).await;
            }
            Err(e) => panic!("no WebDriver session from {}: {e}", chromedriver.display()),
        }
    }
}

/// Clicks `what` and waits until the page it leads to has loaded (a click does not wait for
/// the navigation it starts).
async fn click_through(c: &Client, what: Locator<'_>) {
    c.execute("window.__mouthsyncOldPage = true; return null;", vec![])
        .await
        .unwrap();
    c.find(what).await.unwrap().click().await.unwrap();
    let t0 = Instant::now();
    loop {
        let loaded = c
            .execute(
                "return window.__mouthsyncOldPage === undefined \
                 && document.readyState === 'complete';",
                vec![],
            )
            .await;
        // A script may be refused while the old page unloads: ask again.
        if loaded.is_ok_and(|v| v.as_bool() == Some(true)) {
            return;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "the page did not change after a click"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// The clip name of the rating page on screen.
async fn shown_clip(c: &Client) -> String {
    let src = c
        .find(Locator::Css("video"))
        .await
        .expect("the rating page shows a video")
        .attr("src")
        .await
        .unwrap()
        .expect("the video has a source");
    let name = src
        .rsplit('/')
        .next()
        .and_then(|f| f.strip_suffix(".mp4"))
        .unwrap_or_else(|| panic!("video source {src}"));
    name.to_string()
}

/// Passes a break page, if one is shown.
async fn past_break(c: &Client) {
    if c.title().await.unwrap() == "Break" {
        click_through(c, Locator::Css("a[href^='/next?go']")).await;
    }
}

/// Plays the page's clip with its sound (muted only to spare the headless machine an audio
/// device) until it has played a while or ended; the playback position it reached.
async fn play(c: &Client) -> f64 {
    c.execute(
        "const v = document.querySelector('video'); v.muted = true; v.currentTime = 0; \
         v.play(); return null;",
        vec![],
    )
    .await
    .unwrap();
    let t0 = Instant::now();
    loop {
        let state = c
            .execute(
                "const v = document.querySelector('video'); \
                 return [v.currentTime, v.ended, v.error ? v.error.code : 0, v.readyState];",
                vec![],
            )
            .await
            .unwrap();
        let s = state.as_array().unwrap();
        let t = s[0].as_f64().unwrap();
        let ended = s[1].as_bool().unwrap();
        let err = s[2].as_i64().unwrap();
        assert_eq!(
            err, 0,
            "the browser could not play the clip (MediaError {err})"
        );
        if t > 0.3 || ended {
            return t;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "the clip did not play: currentTime {t}, readyState {}",
            s[3]
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

async fn answer(c: &Client, score: u8, real: bool) {
    let judged = if real { "real" } else { "synthesized" };
    c.find(Locator::Css(&format!("input[name=score][value='{score}']")))
        .await
        .unwrap()
        .click()
        .await
        .unwrap();
    c.find(Locator::Css(&format!(
        "input[name=judged][value='{judged}']"
    )))
    .await
    .unwrap()
    .click()
    .await
    .unwrap();
    click_through(c, Locator::Css("form[action='/answer'] button")).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_rater_in_a_real_browser_plays_answers_resumes_and_is_reported() {
    let browser = Browser {
        chromium: tool("CHROMIUM", "/usr/bin/chromium", "chromium"),
        chromedriver: tool("CHROMEDRIVER", "/usr/bin/chromedriver", "chromium-driver"),
    };
    let dir = tempfile::tempdir().unwrap();
    let ids = dir.path().join("ids.txt");
    std::fs::write(&ids, "bbas3a\nbbbm2p\n").unwrap();
    let study_dir = dir.path().join("study");
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let o = common::study_make(
        &common::grid(),
        &ids,
        &[models.join("avam.model")],
        &study_dir,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let manifest = Manifest::load(&study_dir).unwrap();
    assert_eq!(manifest.clips.len(), 4);

    let db = dir.path().join("answers.sqlite");
    let server = StudyServer::open(
        &study_dir,
        &db,
        ServeOptions {
            admin_token: Some("tok".into()),
            session_size: 2,
            ..Default::default()
        },
    )
    .unwrap();
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let site = format!("http://{}", listener.local_addr().unwrap());
    tokio::spawn(mouthsync::study::serve::run(server, listener));

    let profile = dir.path().join("chromium-profile");
    let (_driver, c) = start_browser(&browser, &profile).await;
    let result = async {
        c.goto(&format!("{site}/")).await.unwrap();
        assert_eq!(c.title().await.unwrap(), "Talking-face viewer study");
        click_through(&c, Locator::Css("form[action='/start'] button")).await;
        assert_eq!(
            c.title().await.unwrap(),
            "Clip 1 of 4",
            "{}",
            c.source().await.unwrap()
        );

        let mut given: Vec<(String, u8, bool)> = Vec::new();
        // First visit: two clips (the first session), the first one played.
        for k in 0..2 {
            let clip = shown_clip(&c).await;
            if k == 0 {
                let t = play(&c).await;
                assert!(t > 0.0);
                if let Ok(path) = std::env::var("STUDY_SCREENSHOT") {
                    let png = c.screenshot().await.unwrap();
                    std::fs::write(&path, &png).unwrap();
                }
                let png = c.screenshot().await.unwrap();
                let img = image::load_from_memory(&png).expect("the screenshot is an image");
                assert!(img.width() >= 600 && img.height() >= 600);
            }
            let (score, real) = (k as u8 + 2, k == 0);
            answer(&c, score, real).await;
            given.push((clip, score, real));
        }
        assert_eq!(c.title().await.unwrap(), "Break");

        // The rater leaves and comes back: the start page offers to continue, and the study
        // goes on with the first clip not yet answered.
        c.goto("about:blank").await.unwrap();
        c.goto(&format!("{site}/")).await.unwrap();
        assert!(
            c.find(Locator::LinkText("Continue where you left off"))
                .await
                .is_ok(),
            "a returning rater is offered to continue"
        );
        click_through(&c, Locator::LinkText("Continue where you left off")).await;
        past_break(&c).await;
        assert_eq!(c.title().await.unwrap(), "Clip 3 of 4");
        let clip = shown_clip(&c).await;
        assert!(given.iter().all(|g| g.0 != clip), "{clip} again");
        // A reload shows the same clip: nothing is answered by reloading.
        c.refresh().await.unwrap();
        assert_eq!(shown_clip(&c).await, clip);
        play(&c).await;
        answer(&c, 5, false).await;
        given.push((clip, 5, false));
        assert_eq!(c.title().await.unwrap(), "Clip 4 of 4");

        // The results page agrees.
        c.goto(&format!("{site}/results?token=tok")).await.unwrap();
        let text = c
            .find(Locator::Css("body"))
            .await
            .unwrap()
            .text()
            .await
            .unwrap();
        assert!(text.contains("3 answers from 1 rater"), "{text}");

        // The study's clip 4, on screen again for the attacks below to name.
        c.goto(&format!("{site}/next")).await.unwrap();
        let clip4 = shown_clip(&c).await;
        let body = |c: &Client| {
            let c = c.clone();
            async move {
                c.find(Locator::Css("body"))
                    .await
                    .unwrap()
                    .text()
                    .await
                    .unwrap()
            }
        };
        // A page of another site whose name was rebound to 127.0.0.1: the browser sends that
        // name, and the server answers nothing but the refusal.
        let port = site.rsplit(':').next().unwrap();
        for path in ["/", "/results?token=tok"] {
            c.goto(&format!("http://rebound.test:{port}{path}"))
                .await
                .unwrap();
            let text = body(&c).await;
            assert!(
                text.contains("addressed to it by its own address"),
                "{path}: {text}"
            );
            assert!(!text.contains("answers from"), "{text}");
        }
        // A form on another origin posting an answer here, as the browser sends it.
        let other = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let other_site = format!("http://{}", other.local_addr().unwrap());
        let form = format!(
            "<!doctype html><title>Elsewhere</title><form method=\"post\" action=\"{site}/answer\">\
             <input name=\"clip\" value=\"{clip4}\"><input name=\"score\" value=\"1\">\
             <input name=\"judged\" value=\"real\"><button>Go</button></form>"
        );
        let elsewhere = axum::Router::new().route(
            "/",
            axum::routing::get(move || async move { axum::response::Html(form) }),
        );
        tokio::spawn(async move { axum::serve(other, elsewhere).await });
        c.goto(&format!("{other_site}/")).await.unwrap();
        assert_eq!(c.title().await.unwrap(), "Elsewhere");
        click_through(&c, Locator::Css("button")).await;
        let text = body(&c).await;
        assert!(
            text.contains("Answers are taken only from the study's own pages"),
            "{text}"
        );
        given
    }
    .await;
    c.close().await.unwrap();
    let given = result;

    // Exactly those answers are stored, from one rater...
    let stored = StudyDb::open_read_only(&db).unwrap().answers().unwrap();
    assert_eq!(stored.len(), 3);
    assert!(stored.iter().all(|a| a.rater == stored[0].rater));
    for (clip, score, real) in &given {
        assert!(
            stored
                .iter()
                .any(|a| &a.clip == clip && a.score == *score && a.judged_real == *real),
            "{clip} {score} {real}: {stored:?}"
        );
    }
    // ...and the report counts exactly them.
    let out = dir.path().join("report");
    let o = common::study_report(&study_dir, &db, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut want: HashMap<String, ([usize; 5], usize)> = HashMap::new();
    for (clip, score, real) in &given {
        let e = want
            .entry(manifest.clip(clip).unwrap().condition.clone())
            .or_default();
        e.0[*score as usize - 1] += 1;
        e.1 += usize::from(*real);
    }
    let mut total = 0;
    for (line, condition, got) in common::table3_rows(&out) {
        let f: Vec<&str> = line.split(',').collect();
        let (counts, real) = want.get(&condition).cloned().unwrap_or_default();
        assert_eq!(got, counts, "{line}");
        assert_eq!(f[10].parse::<usize>().unwrap(), real, "{line}");
        total += got.iter().sum::<usize>();
    }
    assert_eq!(total, 3);
}
