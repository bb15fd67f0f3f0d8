//! Progress of the long corpus verbs (`prepare`, `eval`) as an indicatif bar per stage.

use indicatif::{ProgressBar, ProgressStyle};
use mouthsync::prepare;
use mouthsync_files::note;
use std::sync::Mutex;

/// An indicatif bar per stage.
pub(crate) struct BarProgress {
    bar: Mutex<Option<ProgressBar>>,
}

impl BarProgress {
    pub(crate) fn new() -> Self {
        BarProgress {
            bar: Mutex::new(None),
        }
    }
    pub(crate) fn finish(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).take() {
            b.finish();
        }
    }
}

impl prepare::Progress for BarProgress {
    fn stage(&self, name: &str, total: usize) {
        let mut g = self.bar.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(b) = g.take() {
            b.finish();
        }
        let b = ProgressBar::new(total as u64);
        b.set_style(
            ProgressStyle::with_template(
                "{msg:>18} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        b.set_message(name.to_string());
        *g = Some(b);
    }
    fn tick(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).as_ref() {
            b.inc(1);
        }
    }
    fn message(&self, msg: &str) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).as_ref() {
            b.println(msg);
        } else {
            note!("{msg}");
        }
    }
}
