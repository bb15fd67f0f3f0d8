//! `mouthsync study serve`: the raters' web pages, server-rendered HTML with no script.
//!
//! A rater starts at `/`, gets an anonymous id in a cookie (so closing the browser and coming
//! back resumes), and sees the study's clips one at a time in an order of their own (seeded by
//! the id), in sessions of [`ServeOptions::session_size`] with a break page between. Each clip
//! page asks for the naturalness (1 Bad … 5 Excellent) and then "real recording or
//! synthesised?"; both are sent in one form and stored in one transaction. The clip names are
//! the study's random ones; the manifest that decodes them is never served.
//!
//! Blindness and locking to the machine: every clip is served at one size (padded with a
//! `free` box) with no ETag or Last-Modified; a request naming any host but the bound address
//! (DNS rebinding) gets 421, a POST from another origin 403; `/results` is served only with an
//! admin token; an answer counts only for a clip its rater's page showed; headers must arrive
//! within [`ServeOptions::header_timeout`] and a request be handled (its body read) within
//! [`ServeOptions::request_timeout`]; every response carries security headers (no sniffing, no
//! framing, no script, no referrer to other sites, nothing cached but clips and style).

use super::db::{Answer, Recorded, StudyDb};
use super::{clip_path, is_clip_name, Manifest, Result, SplitMix, StudyError};
use axum::extract::rejection::FormRejection;
use axum::extract::{Path as UrlPath, Query, Request, State};
use axum::http::{header, HeaderMap, HeaderName, HeaderValue, Method, StatusCode};
use axum::middleware::{from_fn, from_fn_with_state, Next};
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Form, Router};
use std::collections::HashMap;
use std::hash::{BuildHasher, Hasher};
use std::net::{IpAddr, SocketAddr};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// Settings of the server.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// The token `/results` needs (`?token=T` or `Authorization: Bearer T`); without one the
    /// server does not serve `/results` at all (`study report` reads the database instead).
    pub admin_token: Option<String>,
    /// Clips per session, after which a break page comes.
    pub session_size: usize,
    /// Longest a client may take to send a request's headers before the connection is closed
    /// (a slow sender would otherwise hold a connection open for ever).
    pub header_timeout: Duration,
    /// Longest a request may take once its headers are in, its body read included (a slow
    /// body would hold a connection as slow headers do); 408 after it.
    pub request_timeout: Duration,
}

impl Default for ServeOptions {
    fn default() -> Self {
        ServeOptions {
            admin_token: None,
            session_size: 10,
            header_timeout: Duration::from_secs(10),
            request_timeout: Duration::from_secs(30),
        }
    }
}

/// The server's state: the study, its database and the settings.
pub struct StudyServer {
    dir: PathBuf,
    manifest: Manifest,
    db: Mutex<StudyDb>,
    opts: ServeOptions,
    /// The size every clip is served at ([`super::common_size`] of the files at start-up).
    clip_size: u64,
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
        if opts.header_timeout.is_zero() || opts.request_timeout.is_zero() {
            return Err(StudyError::Invalid(
                "the header and request timeouts must be above zero".into(),
            ));
        }
        let manifest = Manifest::load(study_dir)?;
        let mut sizes = Vec::with_capacity(manifest.clips.len());
        for c in &manifest.clips {
            let p = clip_path(study_dir, &c.name);
            sizes.push(
                std::fs::symlink_metadata(&p)
                    .map_err(|e| StudyError::io(&p, e))?
                    .len(),
            );
        }
        let clip_size = super::common_size(&sizes);
        let db = StudyDb::open(db)?;
        Ok(StudyServer {
            dir: study_dir.to_path_buf(),
            manifest,
            db: Mutex::new(db),
            opts,
            clip_size,
            id_keys: Default::default(),
            counter: Default::default(),
        })
    }

    /// The routes, for [`run`] or to drive in-process: `addr` is the address the server is
    /// reached at, the only host (with `localhost` on a loopback address) requests may name.
    pub fn router(self, addr: SocketAddr) -> Router {
        let timeout = self.opts.request_timeout;
        Router::new()
            .route("/", get(index))
            .route("/start", post(start))
            .route("/next", get(next))
            .route("/answer", post(answer))
            .route("/clips/{file}", get(clip_file))
            .route("/results", get(results))
            .route("/style.css", get(style))
            .fallback(not_found)
            .with_state(Arc::new(self))
            .layer(from_fn_with_state(Arc::new(Site::new(addr)), guard))
            .layer(from_fn_with_state(timeout, time_limit))
            .layer(from_fn(security_headers))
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
        SplitMix::new(seed).shuffle(&mut order);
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

/// Checks an address to serve on, before anything is created: a non-loopback address needs
/// an admin token (the network would otherwise reach the server with nothing to guard it), and
/// an unspecified one (`0.0.0.0`, `::`) is refused, since requests are accepted only when
/// they name the bound address.
pub fn check_address(addr: SocketAddr, opts: &ServeOptions) -> Result<()> {
    if !addr.ip().is_loopback() && opts.admin_token.is_none() {
        return Err(StudyError::Invalid(format!(
            "{addr} is not a loopback address: give --admin-token so the results are not public"
        )));
    }
    if addr.ip().is_unspecified() {
        return Err(StudyError::Invalid(format!(
            "{addr} is not one address: give the address raters reach (e.g. this machine's \
             192.168.x.y:8080), the only host the server answers to"
        )));
    }
    Ok(())
}

/// Checks `addr` ([`check_address`]) and listens on it.
pub async fn bind(addr: SocketAddr, opts: &ServeOptions) -> Result<tokio::net::TcpListener> {
    check_address(addr, opts)?;
    tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|e| StudyError::Invalid(format!("cannot listen on {addr}: {e}")))
}

/// Serves the study on `listener` (from [`bind`]) until the process ends: HTTP/1.1, each
/// connection closed if a request's headers take longer than the header timeout.
pub async fn run(server: StudyServer, listener: tokio::net::TcpListener) -> Result<()> {
    let addr = listener
        .local_addr()
        .map_err(|e| StudyError::Invalid(format!("the server's address: {e}")))?;
    let timeout = server.opts.header_timeout;
    let app = server.router(addr);
    loop {
        let stream = match listener.accept().await {
            Ok((s, _)) => s,
            Err(e) => {
                // Out of file descriptors or a connection reset before it was taken: the
                // listener itself is fine, so wait a moment rather than spin or stop.
                mouthsync_files::note!("study server: accepting a connection: {e}");
                tokio::time::sleep(Duration::from_millis(100)).await;
                continue;
            }
        };
        let service = hyper_util::service::TowerToHyperService::new(app.clone());
        tokio::spawn(async move {
            let mut b = hyper::server::conn::http1::Builder::new();
            b.timer(hyper_util::rt::TokioTimer::new())
                .header_read_timeout(timeout);
            // A client that goes away or sends garbage ends only its own connection.
            let _ = b
                .serve_connection(hyper_util::rt::TokioIo::new(stream), service)
                .await;
        });
    }
}

/// [`bind`] and [`run`].
pub async fn serve(server: StudyServer, addr: SocketAddr) -> Result<()> {
    let listener = bind(addr, &server.opts).await?;
    run(server, listener).await
}

/// The hosts and origins a request may name: the bound address, and `localhost` with its port
/// when that is a loopback address.
#[derive(Debug)]
struct Site {
    hosts: Vec<String>,
    origins: Vec<String>,
}

impl Site {
    fn new(addr: SocketAddr) -> Self {
        let port = addr.port();
        let mut names = vec![match addr.ip() {
            IpAddr::V4(ip) => ip.to_string(),
            IpAddr::V6(ip) => format!("[{ip}]"),
        }];
        if addr.ip().is_loopback() {
            names.push("localhost".into());
        }
        let mut hosts: Vec<String> = names.iter().map(|n| format!("{n}:{port}")).collect();
        if port == 80 {
            hosts.extend(names);
        }
        let origins = hosts.iter().map(|h| format!("http://{h}")).collect();
        Site { hosts, origins }
    }

    fn host_ok(&self, host: &str) -> bool {
        self.hosts.iter().any(|h| h.eq_ignore_ascii_case(host))
    }

    fn origin_ok(&self, origin: &str) -> bool {
        self.origins.iter().any(|o| o.eq_ignore_ascii_case(origin))
    }
}

/// Refuses a request addressed to another host (a page elsewhere that rebinds its name to this
/// machine names its own host) and a state-changing request from another origin.
async fn guard(State(site): State<Arc<Site>>, req: Request, next: Next) -> Response {
    let host = req
        .headers()
        .get(header::HOST)
        .map(|v| v.to_str().unwrap_or(""));
    let authority = req.uri().authority().map(|a| a.as_str());
    let addressed_here = match (host, authority) {
        (Some(h), a) => site.host_ok(h) && a.is_none_or(|a| site.host_ok(a)),
        (None, Some(a)) => site.host_ok(a),
        (None, None) => false,
    };
    if !addressed_here {
        return fail(
            StatusCode::MISDIRECTED_REQUEST,
            "This server answers only requests addressed to it by its own address.",
        );
    }
    if !matches!(*req.method(), Method::GET | Method::HEAD) {
        let h = req.headers();
        let foreign_origin = h
            .get(header::ORIGIN)
            .is_some_and(|o| !o.to_str().is_ok_and(|o| site.origin_ok(o)));
        // Browsers name the requesting site here even where they send no Origin.
        let foreign_site = h
            .get("sec-fetch-site")
            .is_some_and(|v| !matches!(v.to_str(), Ok("same-origin") | Ok("none")));
        if foreign_origin || foreign_site {
            return fail(
                StatusCode::FORBIDDEN,
                "Answers are taken only from the study's own pages.",
            );
        }
    }
    next.run(req).await
}

/// A request not handled within the request timeout gets 408 and its connection closed.
async fn time_limit(State(limit): State<Duration>, req: Request, next: Next) -> Response {
    match tokio::time::timeout(limit, next.run(req)).await {
        Ok(resp) => resp,
        Err(_) => {
            let mut resp = fail(
                StatusCode::REQUEST_TIMEOUT,
                "The request took too long to arrive.",
            );
            resp.headers_mut()
                .insert(header::CONNECTION, HeaderValue::from_static("close"));
            resp
        }
    }
}

/// Headers every response carries: no MIME sniffing, no framing (clickjacking), no scripts or
/// foreign resources, no referrer to other sites (the token of `/results?token=T` stays here;
/// `no-referrer` would make browsers send `Origin: null` on the study's own form posts, which
/// the origin check must refuse), clips not embeddable by other sites, and nothing cached
/// unless the handler says so.
async fn security_headers(req: Request, next: Next) -> Response {
    let mut resp = next.run(req).await;
    let h = resp.headers_mut();
    let fixed: [(HeaderName, &'static str); 5] = [
        (header::X_CONTENT_TYPE_OPTIONS, "nosniff"),
        (header::X_FRAME_OPTIONS, "DENY"),
        (header::REFERRER_POLICY, "same-origin"),
        (header::CONTENT_SECURITY_POLICY, CSP),
        (
            HeaderName::from_static("cross-origin-resource-policy"),
            "same-origin",
        ),
    ];
    for (k, v) in fixed {
        h.insert(k, HeaderValue::from_static(v));
    }
    h.entry(header::CACHE_CONTROL)
        .or_insert(HeaderValue::from_static("no-store"));
    resp
}

/// The pages have no script, one style sheet of their own and the clips.
pub const CSP: &str = "default-src 'none'; style-src 'self'; media-src 'self'; \
form-action 'self'; frame-ancestors 'none'; base-uri 'none'";

const STYLE: &str = "body{font-family:sans-serif;max-width:46em;margin:2em auto;padding:0 1em;line-height:1.4}\
video{max-width:100%;background:#000}fieldset{margin:1em 0}label{margin-right:1.2em;white-space:nowrap}\
button{font-size:1.1em;padding:.4em 1.2em}table{border-collapse:collapse}td,th{border:1px solid #999;padding:.2em .6em;text-align:right}\
.err{color:#a00}\n";

async fn style() -> Response {
    (
        [
            (header::CONTENT_TYPE, "text/css; charset=utf-8"),
            (header::CACHE_CONTROL, "private, max-age=3600"),
        ],
        STYLE,
    )
        .into_response()
}

async fn not_found() -> Response {
    fail(
        StatusCode::NOT_FOUND,
        "There is no such page in this study.",
    )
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
<title>{t}</title><link rel=\"stylesheet\" href=\"/style.css\"></head><body><h1>{t}</h1>\n{body}\n</body></html>\n",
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

/// A server-side failure: the details (paths among them) go to the operator's log, the rater
/// sees what it means for them.
fn internal(e: StudyError) -> Response {
    mouthsync_files::note!("study server: {e}");
    let msg = match e {
        StudyError::LockedDb { .. } => {
            "The answers database is locked by another process: try again in a moment."
        }
        StudyError::ReadOnlyDb { .. } => {
            "The answers database cannot be written: please tell the study's organiser."
        }
        _ => "The study could not read or record this; the organiser's log says why.",
    };
    fail(StatusCode::INTERNAL_SERVER_ERROR, msg)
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
    if let Err(e) = app.db().mark_shown(&rater, name) {
        return internal(e);
    }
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
        Ok(d) => d,
        Err(e) => return internal(e),
    };
    // An answer to a clip the rater's page never showed (a guess at a name, another rater's
    // clip) would count a judgement of nothing seen.
    if !done.contains(&clip) {
        match db.was_shown(&rater, &clip) {
            Ok(true) => {}
            Ok(false) => {
                return fail(
                    StatusCode::CONFLICT,
                    "This clip has not been shown to you: answer the clip on your page.",
                )
            }
            Err(e) => return internal(e),
        }
    }
    let done = done.len();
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
    let size = app.clip_size;
    let bytes = match tokio::task::spawn_blocking(move || read_clip(&path, size)).await {
        Ok(Ok(b)) => b,
        Ok(Err(e)) => return internal(e),
        Err(e) => return internal(StudyError::Invalid(format!("reading a clip: {e}"))),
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

/// A clip's bytes padded to `size` ([`super::free_box`]). Only a regular file is read: a link
/// put under `clips/` after start-up (checked against the file opened, so not by a race
/// either) is refused, as is a clip grown past the common size.
fn read_clip(path: &Path, size: u64) -> Result<Vec<u8>> {
    use std::io::Read;
    let io = |e| StudyError::io(path, e);
    let bad = |msg: String| StudyError::BadFile {
        path: path.to_path_buf(),
        msg,
    };
    let link = std::fs::symlink_metadata(path).map_err(io)?;
    if !link.file_type().is_file() {
        return Err(bad(
            "not a regular file (a symbolic link?): not served".into()
        ));
    }
    let mut f = std::fs::File::open(path).map_err(io)?;
    let opened = f.metadata().map_err(io)?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if (opened.dev(), opened.ino()) != (link.dev(), link.ino()) {
            return Err(bad("replaced while being opened: not served".into()));
        }
    }
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    f.read_to_end(&mut bytes).map_err(io)?;
    let pad = size
        .checked_sub(bytes.len() as u64)
        .and_then(super::free_box)
        .ok_or_else(|| {
            bad(format!(
                "{} bytes, which cannot be served at the study's common size of {size} \
                 (changed since the server started? restart it)",
                bytes.len()
            ))
        })?;
    bytes.extend_from_slice(&pad);
    Ok(bytes)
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
    // Without a token the page would show any rater the hidden conditions of the clips they
    // answered: it is not served at all.
    let Some(token) = &app.opts.admin_token else {
        return fail(
            StatusCode::FORBIDDEN,
            "The results page is off: the server was started without --admin-token \
             (`mouthsync study report` gives the results).",
        );
    };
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
    fn only_the_bound_address_is_this_site() {
        let lo = Site::new("127.0.0.1:8080".parse().unwrap());
        for h in ["127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080"] {
            assert!(lo.host_ok(h), "{h}");
        }
        for h in [
            "127.0.0.1",
            "127.0.0.1:80",
            "localhost",
            "evil.example:8080",
            "",
        ] {
            assert!(!lo.host_ok(h), "{h}");
        }
        assert!(lo.origin_ok("http://localhost:8080"));
        assert!(!lo.origin_ok("https://localhost:8080"));
        assert!(!lo.origin_ok("null"));
        let v6 = Site::new("[::1]:80".parse().unwrap());
        for h in ["[::1]:80", "[::1]", "localhost"] {
            assert!(v6.host_ok(h), "{h}");
        }
        let lan = Site::new("192.0.2.7:8000".parse().unwrap());
        assert!(lan.host_ok("192.0.2.7:8000"));
        assert!(!lan.host_ok("localhost:8000"));
    }

    #[test]
    fn addresses_are_checked_before_anything_is_made() {
        let token = ServeOptions {
            admin_token: Some("t".into()),
            ..Default::default()
        };
        let none = ServeOptions::default();
        let ok = |a: &str, o: &ServeOptions| check_address(a.parse().unwrap(), o).is_ok();
        assert!(ok("127.0.0.1:0", &none));
        assert!(ok("[::1]:8080", &none));
        assert!(!ok("192.0.2.7:8000", &none));
        assert!(ok("192.0.2.7:8000", &token));
        assert!(!ok("0.0.0.0:8000", &token));
        assert!(!ok("[::]:8000", &token));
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
