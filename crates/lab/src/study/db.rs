//! The study's answers in SQLite: one row per (rater, clip), so a repeated or replayed answer
//! can never count twice, and CHECK constraints as a second guard behind the server's own
//! validation. The clips each rater's page has shown are kept too: an answer counts only for
//! a clip its rater was shown.

use super::{Result, StudyError};
use rusqlite::{params, Connection, ErrorCode, OpenFlags, OptionalExtension};
use std::path::{Path, PathBuf};

const SCHEMA: &str = "
CREATE TABLE IF NOT EXISTS raters (
    id TEXT PRIMARY KEY,
    created INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS answers (
    rater TEXT NOT NULL REFERENCES raters(id),
    clip TEXT NOT NULL,
    score INTEGER NOT NULL CHECK (score BETWEEN 1 AND 5),
    judged_real INTEGER NOT NULL CHECK (judged_real IN (0, 1)),
    session INTEGER NOT NULL CHECK (session >= 1),
    answered INTEGER NOT NULL,
    PRIMARY KEY (rater, clip)
);
CREATE TABLE IF NOT EXISTS shown (
    rater TEXT NOT NULL REFERENCES raters(id),
    clip TEXT NOT NULL,
    shown INTEGER NOT NULL,
    PRIMARY KEY (rater, clip)
);
";

/// One stored answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Answer {
    pub rater: String,
    pub clip: String,
    /// Naturalness, 1 (bad) to 5 (excellent).
    pub score: u8,
    /// "Real recording" (true) or "synthesised" (false).
    pub judged_real: bool,
    pub session: u32,
}

/// What [`StudyDb::record`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Recorded {
    New,
    /// The rater had answered this clip already; the first answer stands.
    Duplicate,
}

pub struct StudyDb {
    conn: Connection,
    path: PathBuf,
}

impl StudyDb {
    /// Opens (or creates) the database for recording. A file without write permission is
    /// refused up front, whoever runs the server (root would otherwise write it anyway), and
    /// so is one SQLite cannot write (a read-only file system).
    pub fn open(path: &Path) -> Result<Self> {
        if let Ok(meta) = std::fs::metadata(path) {
            if meta.permissions().readonly() {
                return Err(StudyError::ReadOnlyDb {
                    path: path.to_path_buf(),
                });
            }
        }
        let conn = Connection::open_with_flags(
            path,
            OpenFlags::SQLITE_OPEN_READ_WRITE
                | OpenFlags::SQLITE_OPEN_CREATE
                | OpenFlags::SQLITE_OPEN_NO_MUTEX,
        )
        .map_err(|e| db_err(path, e))?;
        let db = StudyDb {
            conn,
            path: path.to_path_buf(),
        };
        db.conn
            .execute_batch("PRAGMA foreign_keys = ON; PRAGMA busy_timeout = 5000;")
            .map_err(|e| db.err(e))?;
        db.conn.execute_batch(SCHEMA).map_err(|e| db.err(e))?;
        // A database that opens but cannot take a write fails here, at start-up, rather than
        // at the first rater's first answer.
        db.conn
            .execute_batch("BEGIN IMMEDIATE; COMMIT;")
            .map_err(|e| db.err(e))?;
        Ok(db)
    }

    /// Opens an existing database for reading only (the report).
    pub fn open_read_only(path: &Path) -> Result<Self> {
        if !path.is_file() {
            return Err(StudyError::Invalid(format!(
                "study database {} does not exist",
                path.display()
            )));
        }
        let conn = Connection::open_with_flags(
            path,
            OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX,
        )
        .map_err(|e| db_err(path, e))?;
        let db = StudyDb {
            conn,
            path: path.to_path_buf(),
        };
        let has: Option<String> = db
            .conn
            .query_row(
                "SELECT name FROM sqlite_master WHERE type = 'table' AND name = 'answers'",
                [],
                |r| r.get(0),
            )
            .optional()
            .map_err(|e| db.err(e))?;
        if has.is_none() {
            return Err(StudyError::Invalid(format!(
                "{} is not a study database (no answers table)",
                path.display()
            )));
        }
        Ok(db)
    }

    fn err(&self, e: rusqlite::Error) -> StudyError {
        db_err(&self.path, e)
    }

    pub fn add_rater(&self, id: &str) -> Result<()> {
        self.conn
            .execute(
                "INSERT INTO raters (id, created) VALUES (?1, ?2)",
                params![id, now()],
            )
            .map_err(|e| self.err(e))?;
        Ok(())
    }

    pub fn has_rater(&self, id: &str) -> Result<bool> {
        let n: i64 = self
            .conn
            .query_row("SELECT COUNT(*) FROM raters WHERE id = ?1", [id], |r| {
                r.get(0)
            })
            .map_err(|e| self.err(e))?;
        Ok(n > 0)
    }

    /// Notes that `rater`'s page showed `clip` (again: no change).
    pub fn mark_shown(&self, rater: &str, clip: &str) -> Result<()> {
        self.conn
            .execute(
                "INSERT INTO shown (rater, clip, shown) VALUES (?1, ?2, ?3)
                 ON CONFLICT (rater, clip) DO NOTHING",
                params![rater, clip, now()],
            )
            .map_err(|e| self.err(e))?;
        Ok(())
    }

    /// Whether `rater`'s page has shown `clip`.
    pub fn was_shown(&self, rater: &str, clip: &str) -> Result<bool> {
        let n: i64 = self
            .conn
            .query_row(
                "SELECT COUNT(*) FROM shown WHERE rater = ?1 AND clip = ?2",
                [rater, clip],
                |r| r.get(0),
            )
            .map_err(|e| self.err(e))?;
        Ok(n > 0)
    }

    /// The clips `rater` has answered.
    pub fn answered(&self, rater: &str) -> Result<std::collections::HashSet<String>> {
        let mut st = self
            .conn
            .prepare_cached("SELECT clip FROM answers WHERE rater = ?1")
            .map_err(|e| self.err(e))?;
        let rows = st
            .query_map([rater], |r| r.get::<_, String>(0))
            .map_err(|e| self.err(e))?;
        rows.collect::<rusqlite::Result<_>>()
            .map_err(|e| self.err(e))
    }

    /// Records one answer in one transaction: both halves (score and judgement) or nothing,
    /// and a second answer to the same clip leaves the first unchanged.
    pub fn record(&mut self, a: &Answer) -> Result<Recorded> {
        let path = self.path.clone();
        let tx = self.conn.transaction().map_err(|e| db_err(&path, e))?;
        let n = tx
            .execute(
                "INSERT INTO answers (rater, clip, score, judged_real, session, answered)
                 VALUES (?1, ?2, ?3, ?4, ?5, ?6)
                 ON CONFLICT (rater, clip) DO NOTHING",
                params![
                    a.rater,
                    a.clip,
                    a.score,
                    a.judged_real as i64,
                    a.session,
                    now()
                ],
            )
            .map_err(|e| db_err(&path, e))?;
        tx.commit().map_err(|e| db_err(&path, e))?;
        Ok(if n == 1 {
            Recorded::New
        } else {
            Recorded::Duplicate
        })
    }

    /// Every answer, by rater then time.
    pub fn answers(&self) -> Result<Vec<Answer>> {
        let mut st = self
            .conn
            .prepare(
                "SELECT rater, clip, score, judged_real, session FROM answers
                 ORDER BY rater, answered, rowid",
            )
            .map_err(|e| self.err(e))?;
        let rows = st
            .query_map([], |r| {
                Ok(Answer {
                    rater: r.get(0)?,
                    clip: r.get(1)?,
                    score: r.get(2)?,
                    judged_real: r.get::<_, i64>(3)? != 0,
                    session: r.get(4)?,
                })
            })
            .map_err(|e| self.err(e))?;
        rows.collect::<rusqlite::Result<_>>()
            .map_err(|e| self.err(e))
    }
}

fn db_err(path: &Path, e: rusqlite::Error) -> StudyError {
    let code = e.sqlite_error_code();
    if code == Some(ErrorCode::ReadOnly) {
        StudyError::ReadOnlyDb {
            path: path.to_path_buf(),
        }
    } else if matches!(
        code,
        Some(ErrorCode::DatabaseBusy) | Some(ErrorCode::DatabaseLocked)
    ) {
        StudyError::LockedDb {
            path: path.to_path_buf(),
        }
    } else {
        StudyError::Db {
            path: path.to_path_buf(),
            source: e,
        }
    }
}

fn now() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as i64)
}
