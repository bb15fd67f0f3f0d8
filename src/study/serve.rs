//! `mouthsync study serve`: the raters' web pages, server-rendered HTML with no script.
//!
//! A rater starts at `/`, gets an anonymous id in a cookie (so closing the browser and coming
//! back resumes), and sees the study's clips one at a time in an order of their own (seeded by
//! the id), in sessions of [`ServeOptions::session_size`] with a break page between. Each clip
//! page asks for the naturalness (1 Bad … 5 Excellent) and then "real recording or
//! synthesised?"; both are sent in one form and stored in one transaction. The clip names are
//! the study's random ones; the manifest that decodes them is never served.

use super::db::{Answer, Recorded, StudyDb};
use super::{clip_path, is_clip_name, Manifest, Result, SplitMix, StudyError};
use axum::extract::rejection::FormRejection;
use axum::extract::{Path as UrlPath, Query, State};
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Form, Router};
use std::collections::HashMap;
use std::hash::{BuildHasher, Hasher};
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Settings of the server.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// When set, `/results` needs it (`?token=T` or `Authorization: Bearer T`).
    pub admin_token: Option<String>,
    /// Clips per session, after which a break page comes.
    pub session_size: usize,
}

impl Default for ServeOptions {
    fn default() -> Self {
        ServeOptions {
            admin_token: None,
            session_size: 10,
        }
    }
}

/// The server's state: the study, its database and the settings.
pub struct StudyServer {
    dir: PathBuf,
    manifest: Manifest,
    db: Mutex<StudyDb>,
    opts: ServeOptions,
    /// Randomly keyed per process: rater ids come from hashing a counter with it.
    id_keys: std::collections::hash_map::RandomState,
    counter: std::sync::atomic::AtomicU64,
}

const COOKIE: &str = "mouthsync_rater";
const RATER_ID_LEN: usize = 32;

impl StudyServer {
    /// Opens the study directory and the answers database (created if missing).
    pub fn open(study_dir: &Path, db: &Path, opts: ServeOptions) -> Result<Self> {
        if opts.session_size == 0 {
            return Err(StudyError::Invalid(
                "the session size must be at least 1".into(),
            ));
        }
        if opts.admin_token.as_deref().is_some_and(str::is_empty) {
            return Err(StudyError::Invalid("the admin token is empty".into()));
        }
        let manifest = Manifest::load(study_dir)?;
        let db = StudyDb::open(db)?;
        Ok(StudyServer {
            dir: study_dir.to_path_buf(),
            manifest,
            db: Mutex::new(db),
            opts,
            id_keys: Default::default(),
            counter: Default::default(),
        })
    }

    /// The routes, for [`serve`] or to drive in-process.
    pub fn router(self) -> Router {
        Router::new()
            .route("/", get(index))
            .route("/start", post(start))
            .route("/next", get(next))
            .route("/answer", post(answer))
            .route("/clips/{file}", get(clip_file))
            .route("/results", get(results))
            .with_state(Arc::new(self))
    }

    fn new_rater_id(&self) -> String {
        let n = self
            .counter
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let t = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as u64);
        let mut out = String::with_capacity(RATER_ID_LEN);
        for half in 0..2u64 {
            let mut h = self.id_keys.build_hasher();
            h.write_u64(n);
            h.write_u64(t);
            h.write_u64(half);
            out.push_str(&format!("{:016x}", h.finish()));
        }
        out
    }

    fn db(&self) -> std::sync::MutexGuard<'_, StudyDb> {
        // A handler that panicked mid-query leaves SQLite consistent (transactions roll back),
        // so a poisoned lock is still usable.
        self.db.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The rater's own order of the clips (indices into the manifest).
    fn order(&self, rater: &str) -> Vec<usize> {
        let mut seed = 0xcbf2_9ce4_8422_2325u64;
        for b in rater.bytes() {
            seed = (seed ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
        let mut order: Vec<usize> = (0..self.manifest.clips.len()).collect();
        SplitMix(seed).shuffle(&mut order);
        order
    }

    /// The rater named by the request's cookie, if the database knows them.
    fn rater(&self, headers: &HeaderMap) -> std::result::Result<Option<String>, Response> {
        let Some(id) = cookie(headers, COOKIE) else {
            return Ok(None);
        };
        if id.len() != RATER_ID_LEN || !id.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Ok(None);
        }
        match self.db().has_rater(&id) {
            Ok(true) => Ok(Some(id)),
            Ok(false) => Ok(None),
            Err(e) => Err(internal(e)),
        }
    }
}

/// Serves the study on `addr` until the process ends. A non-loopback address needs an admin
/// token: the results page would otherwise be open to the network.
pub async fn serve(server: StudyServer, addr: SocketAddr) -> Result<()> {
    if !addr.ip().is_loopback() && server.opts.admin_token.is_none() {
        return Err(StudyError::Invalid(format!(
            "{addr} is not a loopback address: give --admin-token so the results are not public"
        )));
    }
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|e| StudyError::Invalid(format!("cannot listen on {addr}: {e}")))?;
    axum::serve(listener, server.router())
        .await
        .map_err(|e| StudyError::Invalid(format!("server on {addr}: {e}")))
}

type App = State<Arc<StudyServer>>;

fn cookie(headers: &HeaderMap, name: &str) -> Option<String> {
    headers
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(';'))
        .filter_map(|kv| kv.trim().split_once('='))
        .find(|(k, _)| *k == name)
        .map(|(_, v)| v.to_string())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn page(title: &str, body: &str) -> Html<String> {
    Html(format!(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
<title>{t}</title><style>body{{font-family:sans-serif;max-width:46em;margin:2em auto;padding:0 1em;line-height:1.4}}\
video{{max-width:100%;background:#000}}fieldset{{margin:1em 0}}label{{margin-right:1.2em;white-space:nowrap}}\
button{{font-size:1.1em;padding:.4em 1.2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:.2em .6em;text-align:right}}\
.err{{color:#a00}}</style></head><body><h1>{t}</h1>\n{body}\n</body></html>\n",
        t = esc(title)
    ))
}

fn fail(status: StatusCode, msg: &str) -> Response {
    (
        status,
        page(
            "Something is wrong",
            &format!(
                "<p class=\"err\">{}</p><p><a href=\"/next\">Back to the study</a></p>",
                esc(msg)
            ),
        ),
    )
        .into_response()
}

fn internal(e: StudyError) -> Response {
    mouthsync_files::note!("study server: {e}");
    fail(
        StatusCode::INTERNAL_SERVER_ERROR,
        &format!("The study could not record or read answers: {e}"),
    )
}

async fn index(State(app): App, headers: HeaderMap) -> Response {
    let known = match app.rater(&headers) {
        Ok(r) => r.is_some(),
        Err(resp) => return resp,
    };
    let n = app.manifest.clips.len();
    let sessions = n.div_ceil(app.opts.session_size);
    let action = if known {
        "<p><a href=\"/next\">Continue where you left off</a></p>".to_string()
    } else {
        "<form method=\"post\" action=\"/start\"><button>Start</button></form>".to_string()
    };
    page(
        "Talking-face viewer study",
        &format!(
            "<p>You will watch {n} short clips of a talking face, with sound, one at a time \
({sessions} session(s) of up to {size}; take a break between sessions if you like). \
Some are real recordings of the mouth, some are synthesised from the speech.</p>\
<p>For each clip: watch it (you may replay it), then <b>1.</b> score how natural the mouth's \
movement looks, from 1 (Bad) to 5 (Excellent), and <b>2.</b> say whether you think it is a real \
recording or synthesised. Your answers are anonymous: you get a random rater id kept in a \
cookie, so you can close the page and resume later in the same browser.</p>{action}",
            size = app.opts.session_size
        ),
    )
    .into_response()
}

async fn start(State(app): App, headers: HeaderMap) -> Response {
    match app.rater(&headers) {
        Ok(Some(_)) => return Redirect::to("/next").into_response(),
        Ok(None) => {}
        Err(resp) => return resp,
    }
    let id = app.new_rater_id();
    if let Err(e) = app.db().add_rater(&id) {
        return internal(e);
    }
    let mut resp = Redirect::to("/next").into_response();
    let c = format!("{COOKIE}={id}; Path=/; HttpOnly; SameSite=Strict; Max-Age=31536000");
    match HeaderValue::from_str(&c) {
        Ok(v) => {
            resp.headers_mut().insert(header::SET_COOKIE, v);
            resp
        }
        Err(_) => fail(
            StatusCode::INTERNAL_SERVER_ERROR,
            "could not set the cookie",
        ),
    }
}

async fn next(
    State(app): App,
    headers: HeaderMap,
    Query(q): Query<HashMap<String, String>>,
) -> Response {
    let rater = match app.rater(&headers) {
        Ok(Some(r)) => r,
        Ok(None) => return Redirect::to("/").into_response(),
        Err(resp) => return resp,
    };
    let done = match app.db().answered(&rater) {
        Ok(d) => d,
        Err(e) => return internal(e),
    };
    let total = app.manifest.clips.len();
    let size = app.opts.session_size;
    let sessions = total.div_ceil(size);
    let k = done.len();
    let Some(&i) = app
        .order(&rater)
        .iter()
        .find(|&&i| !done.contains(&app.manifest.clips[i].name))
    else {
        return page(
            "Thank you",
            &format!("<p>You have answered all {total} clips. You may close this page.</p>"),
        )
        .into_response();
    };
    if k > 0 && k.is_multiple_of(size) && !q.contains_key("go") {
        return page(
            "Break",
            &format!(
                "<p>Session {} of {sessions} is done. Rest your eyes; continue when ready.</p>\
<p><a href=\"/next?go=1\">Start session {}</a></p>",
                k / size,
                k / size + 1
            ),
        )
        .into_response();
    }
    let name = &app.manifest.clips[i].name;
    let scores = [
        (1, "Bad"),
        (2, "Poor"),
        (3, "Fair"),
        (4, "Good"),
        (5, "Excellent"),
    ]
    .iter()
    .map(|(v, l)| {
        format!(
            "<label><input type=\"radio\" name=\"score\" value=\"{v}\" required> {v} {l}</label>"
        )
    })
    .collect::<String>();
    page(
        &format!("Clip {} of {total}", k + 1),
        &format!(
            "<p>Session {} of {sessions}.</p>\
<video src=\"/clips/{name}.mp4\" controls autoplay playsinline preload=\"auto\"></video>\
<form method=\"post\" action=\"/answer\"><input type=\"hidden\" name=\"clip\" value=\"{name}\">\
<fieldset><legend>1. How natural does the mouth's movement look?</legend>{scores}</fieldset>\
<fieldset><legend>2. Is this a real recording or synthesised?</legend>\
<label><input type=\"radio\" name=\"judged\" value=\"real\" required> Real recording</label>\
<label><input type=\"radio\" name=\"judged\" value=\"synthesized\" required> Synthesised</label></fieldset>\
<button>Submit and next</button></form>",
            k / size + 1
        ),
    )
    .into_response()
}

/// The fields of an answer, checked: nothing but `clip`, `score` (1–5) and `judged`
/// (`real`/`synthesized`), each exactly once.
fn parse_answer(fields: &[(String, String)]) -> std::result::Result<(String, u8, bool), String> {
    let mut clip = None;
    let mut score = None;
    let mut judged = None;
    for (k, v) in fields {
        let slot = match k.as_str() {
            "clip" => &mut clip,
            "score" => &mut score,
            "judged" => &mut judged,
            other => return Err(format!("unexpected field `{}`", other.escape_debug())),
        };
        if slot.replace(v.as_str()).is_some() {
            return Err(format!("the field `{k}` is given twice"));
        }
    }
    let clip = clip.ok_or("the answer names no clip")?;
    let score = score.ok_or("choose a naturalness score (1 to 5)")?;
    let judged = judged.ok_or("say whether the clip is a real recording or synthesised")?;
    let score: u8 = match score {
        "1" | "2" | "3" | "4" | "5" => score.parse().map_err(|_| "bad score")?,
        _ => return Err("the naturalness score must be 1, 2, 3, 4 or 5".into()),
    };
    let judged_real = match judged {
        "real" => true,
        "synthesized" | "synthesised" => false,
        _ => return Err("the judgement must be `real` or `synthesized`".into()),
    };
    Ok((clip.to_string(), score, judged_real))
}

async fn answer(
    State(app): App,
    headers: HeaderMap,
    form: std::result::Result<Form<Vec<(String, String)>>, FormRejection>,
) -> Response {
    let rater = match app.rater(&headers) {
        Ok(Some(r)) => r,
        Ok(None) => {
            return fail(
                StatusCode::FORBIDDEN,
                "No rater id: start the study at / (cookies must be allowed).",
            )
        }
        Err(resp) => return resp,
    };
    let Form(fields) = match form {
        Ok(f) => f,
        Err(e) => {
            return fail(
                StatusCode::BAD_REQUEST,
                &format!("The answer is not a form: {e}"),
            )
        }
    };
    let (clip, score, judged_real) = match parse_answer(&fields) {
        Ok(a) => a,
        Err(msg) => return fail(StatusCode::BAD_REQUEST, &msg),
    };
    if app.manifest.clip(&clip).is_none() {
        return fail(
            StatusCode::NOT_FOUND,
            "There is no such clip in this study.",
        );
    }
    let mut db = app.db();
    let done = match db.answered(&rater) {
        Ok(d) => d.len(),
        Err(e) => return internal(e),
    };
    let a = Answer {
        rater,
        clip,
        score,
        judged_real,
        session: (done / app.opts.session_size + 1) as u32,
    };
    match db.record(&a) {
        // A repeated submission (back button, double click, replay) goes on as if it were the
        // first: the stored answer stands and the rater sees the next clip.
        Ok(Recorded::New) | Ok(Recorded::Duplicate) => Redirect::to("/next").into_response(),
        Err(e) => internal(e),
    }
}

async fn clip_file(
    State(app): App,
    UrlPath(file): UrlPath<String>,
    headers: HeaderMap,
) -> Response {
    let name = file.strip_suffix(".mp4").unwrap_or("");
    // Only names in the manifest map to files: no path from the request reaches the disk.
    if !is_clip_name(name) || app.manifest.clip(name).is_none() {
        return fail(
            StatusCode::NOT_FOUND,
            "There is no such clip in this study.",
        );
    }
    let path = clip_path(&app.dir, name);
    let bytes = match tokio::fs::read(&path).await {
        Ok(b) => b,
        Err(e) => return internal(StudyError::io(&path, e)),
    };
    let len = bytes.len();
    let base = [
        (header::CONTENT_TYPE, "video/mp4"),
        (header::ACCEPT_RANGES, "bytes"),
        (header::CACHE_CONTROL, "private, max-age=3600"),
    ];
    // Browsers (Safari always) fetch video in byte ranges; one range is all they ask for.
    if let Some(range) = headers.get(header::RANGE).and_then(|v| v.to_str().ok()) {
        return match parse_range(range, len) {
            Some((a, b)) => (
                StatusCode::PARTIAL_CONTENT,
                base,
                [(header::CONTENT_RANGE, format!("bytes {a}-{b}/{len}"))],
                bytes[a..=b].to_vec(),
            )
                .into_response(),
            None => (
                StatusCode::RANGE_NOT_SATISFIABLE,
                [(header::CONTENT_RANGE, format!("bytes */{len}"))],
            )
                .into_response(),
        };
    }
    (StatusCode::OK, base, bytes).into_response()
}

/// A single `bytes=a-b`, `bytes=a-` or `bytes=-n` range within `len` bytes, inclusive.
fn parse_range(s: &str, len: usize) -> Option<(usize, usize)> {
    let spec = s.trim().strip_prefix("bytes=")?;
    if spec.contains(',') || len == 0 {
        return None;
    }
    let (a, b) = spec.split_once('-')?;
    let (a, b) = match (a.trim(), b.trim()) {
        ("", n) => {
            let n: usize = n.parse().ok()?;
            (len.checked_sub(n.min(len))?, len - 1)
        }
        (a, "") => (a.parse().ok()?, len - 1),
        (a, b) => (a.parse().ok()?, b.parse::<usize>().ok()?.min(len - 1)),
    };
    (a <= b && a < len).then_some((a, b))
}

async fn results(
    State(app): App,
    headers: HeaderMap,
    Query(q): Query<HashMap<String, String>>,
) -> Response {
    if let Some(token) = &app.opts.admin_token {
        let bearer = headers
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        let given = q.get("token").map(String::as_str).or(bearer);
        if !given.is_some_and(|g| constant_time_eq(g.as_bytes(), token.as_bytes())) {
            return fail(
                StatusCode::UNAUTHORIZED,
                "The results need the admin token (?token=T).",
            );
        }
    }
    let answers = match app.db().answers() {
        Ok(a) => a,
        Err(e) => return internal(e),
    };
    match super::report::Summary::compute(&app.manifest, &answers) {
        Ok(s) => page("Viewer study: results", &s.to_html()).into_response(),
        Err(e) => internal(e),
    }
}

fn constant_time_eq(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert_eq!(parse_range("bytes=0-9", 100), Some((0, 9)));
        assert_eq!(parse_range("bytes=90-", 100), Some((90, 99)));
        assert_eq!(parse_range("bytes=-10", 100), Some((90, 99)));
        assert_eq!(parse_range("bytes=0-1000", 100), Some((0, 99)));
        assert_eq!(parse_range("bytes=100-", 100), None);
        assert_eq!(parse_range("bytes=5-2", 100), None);
        assert_eq!(parse_range("bytes=0-1,3-4", 100), None);
        assert_eq!(parse_range("items=0-1", 100), None);
    }

    #[test]
    fn answers_are_checked() {
        let f = |v: &[(&str, &str)]| {
            parse_answer(
                &v.iter()
                    .map(|(a, b)| (a.to_string(), b.to_string()))
                    .collect::<Vec<_>>(),
            )
        };
        assert_eq!(
            f(&[("clip", "x"), ("score", "4"), ("judged", "real")]),
            Ok(("x".into(), 4, true))
        );
        assert!(f(&[("clip", "x"), ("score", "6"), ("judged", "real")]).is_err());
        assert!(f(&[("clip", "x"), ("score", "4"), ("judged", "maybe")]).is_err());
        assert!(f(&[("clip", "x"), ("score", "4")]).is_err());
        assert!(f(&[
            ("clip", "x"),
            ("score", "4"),
            ("score", "5"),
            ("judged", "real")
        ])
        .is_err());
        assert!(f(&[
            ("clip", "x"),
            ("score", "4"),
            ("judged", "real"),
            ("x", "1")
        ])
        .is_err());
    }
}
