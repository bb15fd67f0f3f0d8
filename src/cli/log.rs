//! Status and log lines of `cues` as Rhubarb Lip Sync writes them, so that its integrations
//! read ours unchanged:
//!
//! * `--machineReadable`: every stderr line is one JSON event — `start` (with `file`),
//!   `progress` (with `value`, 0–1, only when the whole percentage grows), `success`, `failure`
//!   (with `reason`) and `log` — each with `"log": { "level", "message" }`, laid out as Rhubarb
//!   lays them out;
//! * `--logFile F --logLevel L`: entries of level `L` and above, one a line,
//!   `[YYYY-MM-DD HH:MM:SS] THREAD [Level] message` (UTC), including Rhubarb's timed events
//!   (`##shape[0.00-0.05]: X`) at debug level;
//! * otherwise mouthsync's own messages (`-q`: only entries at `--consoleLevel` and above).

use anyhow::{Context, Result};
use mouthsync_files::note;
use std::io::Write;
use std::path::Path;
use std::sync::Mutex;

/// Rhubarb's log levels, lowest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, clap::ValueEnum)]
pub enum Level {
    Trace,
    Debug,
    Info,
    #[value(alias = "warning")]
    Warn,
    Error,
    Fatal,
}

impl Level {
    /// The name Rhubarb writes.
    pub fn name(self) -> &'static str {
        match self {
            Level::Trace => "Trace",
            Level::Debug => "Debug",
            Level::Info => "Info",
            Level::Warn => "Warn",
            Level::Error => "Error",
            Level::Fatal => "Fatal",
        }
    }
}

/// What stderr shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Console {
    /// mouthsync's messages (warnings, what was written).
    Nice,
    /// Only entries at the console level and above.
    Quiet,
    /// One of Rhubarb's JSON events a line.
    Machine,
}

/// Where the status and log lines of a run go.
pub struct Log {
    console: Console,
    console_level: Level,
    file: Option<(Mutex<std::fs::File>, Level)>,
    last_percent: Mutex<i64>,
}

/// A JSON string literal.
fn quoted(s: &str) -> String {
    serde_json::Value::from(s).to_string()
}

/// Rhubarb's `"log": { ... }` member.
fn log_member(level: Level, message: &str) -> String {
    format!(
        "\"log\": {{ \"level\": \"{}\", \"message\": {} }}",
        level.name(),
        quoted(message)
    )
}

/// `YYYY-MM-DD HH:MM:SS` of now, UTC.
fn timestamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} {:02}:{:02}:{:02}",
        rem / 3600,
        rem / 60 % 60,
        rem % 60
    )
}

impl Log {
    /// A log to stderr only.
    pub fn new(console: Console, console_level: Level) -> Self {
        Log {
            console,
            console_level,
            file: None,
            last_percent: Mutex::new(-1),
        }
    }

    /// Also writes entries of `level` and above to the file at `path` (created or truncated).
    pub fn with_file(mut self, path: &Path, level: Level) -> Result<Self> {
        let f = std::fs::File::create(path)
            .with_context(|| format!("creating the log file {}", path.display()))?;
        self.file = Some((Mutex::new(f), level));
        Ok(self)
    }

    /// What stderr shows.
    pub fn console(&self) -> Console {
        self.console
    }

    /// Whether stderr carries JSON events.
    pub fn machine(&self) -> bool {
        self.console == Console::Machine
    }

    fn to_file(&self, level: Level, message: &str) {
        if let Some((f, min)) = &self.file {
            if level >= *min {
                let thread = rayon::current_thread_index().map_or(0, |i| i + 1);
                if let Ok(mut f) = f.lock() {
                    // A log line that cannot be written must not fail the run it describes.
                    let _ = writeln!(f, "[{}] {thread} [{}] {message}", timestamp(), level.name());
                    let _ = f.flush();
                }
            }
        }
    }

    /// An ordinary entry.
    pub fn log(&self, level: Level, message: &str) {
        self.to_file(level, message);
        match self.console {
            Console::Machine if level >= self.console_level => {
                note!("{{ \"type\": \"log\", {} }}", log_member(level, message));
            }
            // mouthsync says its warnings unless asked to be quiet.
            Console::Nice if level == Level::Warn => note!("warning: {message}"),
            Console::Nice if level >= Level::Error => note!("error: {message}"),
            Console::Nice | Console::Quiet if level >= self.console_level => {
                note!("[{}] {message}", level.name());
            }
            _ => {}
        }
    }

    /// A message for people: shown without `-q` and `--machineReadable`, logged at info.
    pub fn say(&self, message: &str) {
        self.to_file(Level::Info, message);
        if self.console == Console::Nice {
            note!("{message}");
        }
    }

    /// Rhubarb's timed event (`##shape[0.00-0.05]: X`), at debug level.
    pub fn timed(&self, kind: &str, start: f64, end: f64, value: &str) {
        self.log(
            Level::Debug,
            &format!("##{kind}[{start:.2}-{end:.2}]: {value}"),
        );
    }

    /// The run starts on `file`.
    pub fn start(&self, file: &Path) {
        let message = format!("Application startup. Input file: {}.", file.display());
        self.to_file(Level::Info, &message);
        if self.machine() {
            note!(
                "{{ \"type\": \"start\", \"file\": {}, {} }}",
                quoted(&file.display().to_string()),
                log_member(Level::Info, &message)
            );
        }
    }

    /// The run is `value` (0–1) done.
    pub fn progress(&self, value: f64) {
        let value = value.clamp(0.0, 1.0);
        let percent = (value * 100.0) as i64;
        let message = format!("Progress: {percent}%");
        self.to_file(Level::Trace, &message);
        let Ok(mut last) = self.last_percent.lock() else {
            return;
        };
        if self.machine() && percent > *last {
            *last = percent;
            note!(
                "{{ \"type\": \"progress\", \"value\": {value:.2}, {} }}",
                log_member(Level::Trace, &message)
            );
        }
    }

    /// The run succeeded.
    pub fn success(&self) {
        let message = "Application terminating normally.";
        self.to_file(Level::Info, message);
        if self.machine() {
            note!(
                "{{ \"type\": \"success\", {} }}",
                log_member(Level::Info, message)
            );
        }
    }

    /// The run failed because of `reason`; said on stderr in every mode.
    pub fn failure(&self, reason: &str) {
        let message = format!("Application terminating with error: {reason}");
        self.to_file(Level::Fatal, &message);
        if self.machine() {
            note!(
                "{{ \"type\": \"failure\", \"reason\": {}, {} }}",
                quoted(reason),
                log_member(Level::Fatal, &message)
            );
        } else {
            note!("error: {reason}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timestamps_are_civil_dates() {
        let t = timestamp();
        assert_eq!(t.len(), 19, "{t}");
        assert_eq!(&t[4..5], "-");
        assert_eq!(&t[13..14], ":");
        let year: i32 = t[..4].parse().unwrap();
        assert!((2024..2200).contains(&year), "{t}");
    }

    #[test]
    fn levels_order_as_rhubarbs() {
        assert!(Level::Trace < Level::Debug && Level::Warn < Level::Error);
        assert!(Level::Error < Level::Fatal);
        assert_eq!(
            log_member(Level::Warn, "a \"b\""),
            "\"log\": { \"level\": \"Warn\", \"message\": \"a \\\"b\\\"\" }"
        );
    }
}
