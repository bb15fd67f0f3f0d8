//! A render in two halves side by side: the frames made a batch at a time on the caller's
//! thread (and the pool), and pushed into the sink on a thread of its own, a batch behind. On
//! two cores the sink, whose encoder is the largest stage, no longer waits for the frames.

use std::sync::mpsc::SyncSender;
use std::time::{Duration, Instant};

use crate::error::RenderError;
use crate::output::{FrameSink, WriteSummary};

/// Where [`push_behind`]'s maker sends its frames, a batch at a time.
#[derive(Debug)]
pub struct Batches<T> {
    to_sink: SyncSender<Option<Vec<T>>>,
}

impl<T> Batches<T> {
    /// Hands the next batch to the sink's thread, waiting while it pushes the one before.
    /// False when the sink has stopped on an error (which [`push_behind`] returns): there is
    /// no use in making more.
    pub fn send(&self, frames: Vec<T>) -> bool {
        self.to_sink.send(Some(frames)).is_ok()
    }
}

/// How [`push_behind`] failed.
#[derive(Debug)]
pub enum PushBehindError<E> {
    /// The sink's thread panicked.
    Panicked,
    /// The maker's own error.
    Make(E),
    /// The sink's error, pushing or finishing.
    Sink(RenderError),
    /// The sink's thread stopped before the last batch without an error of its own.
    Unfinished,
}

/// Runs `make`, which sends the frames in order to [`Batches::send`], while a thread of its own
/// pushes each batch into `sink` with `push` and, once `make` has returned `Ok`, finishes it.
/// The channel holds no batch, so at most two are alive: one being pushed, one being made.
/// After a failed batch the sink is left unfinished, and its temporary output goes with it.
///
/// Returns the sink's summary and how long its thread was busy pushing and finishing.
///
/// # Errors
/// In this order: [`PushBehindError::Panicked`], `make`'s error, the sink's, and
/// [`PushBehindError::Unfinished`].
pub fn push_behind<T: Send, E>(
    sink: &mut dyn FrameSink,
    push: impl Fn(&mut dyn FrameSink, &T) -> Result<(), RenderError> + Send,
    make: impl FnOnce(&Batches<T>) -> Result<(), E>,
) -> Result<(WriteSummary, Duration), PushBehindError<E>> {
    let (to_sink, batches) = std::sync::mpsc::sync_channel::<Option<Vec<T>>>(0);
    std::thread::scope(|scope| {
        let pusher = scope.spawn(
            move || -> Result<Option<(WriteSummary, Duration)>, RenderError> {
                let mut busy = Duration::ZERO;
                for batch in batches {
                    let t = Instant::now();
                    let Some(frames) = batch else {
                        let summary = sink.finish()?;
                        return Ok(Some((summary, busy + t.elapsed())));
                    };
                    for f in &frames {
                        push(&mut *sink, f)?;
                    }
                    busy += t.elapsed();
                }
                Ok(None)
            },
        );
        let batches = Batches { to_sink };
        let made = make(&batches);
        if made.is_ok() {
            // A send error here means the sink's own error, returned by its join.
            let _ = batches.to_sink.send(None);
        }
        drop(batches);
        let pushed = pusher.join().map_err(|_| PushBehindError::Panicked)?;
        made.map_err(PushBehindError::Make)?;
        pushed
            .map_err(PushBehindError::Sink)?
            .ok_or(PushBehindError::Unfinished)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::FrameBuffer;
    use image::RgbImage;

    fn frame(k: u8) -> RgbImage {
        RgbImage::from_pixel(2, 2, image::Rgb([k, 0, 0]))
    }

    #[test]
    fn every_batch_is_pushed_in_order_and_the_sink_finished() {
        let mut sink = FrameBuffer::new(25.0);
        let (summary, _) = push_behind(
            &mut sink,
            |s, f: &RgbImage| s.push(f),
            |batches| -> Result<(), ()> {
                for b in 0..3u8 {
                    assert!(batches.send((0..4).map(|k| frame(4 * b + k)).collect()));
                }
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(summary.frames, 12);
        let firsts: Vec<u8> = sink.frames.iter().map(|f| f.get_pixel(0, 0).0[0]).collect();
        assert_eq!(firsts, (0..12).collect::<Vec<u8>>());
    }

    /// A sink that refuses its second frame.
    struct Refusing(u64);

    impl FrameSink for Refusing {
        fn push(&mut self, _: &RgbImage) -> Result<(), RenderError> {
            self.0 += 1;
            if self.0 == 2 {
                Err(RenderError::NoFrames)
            } else {
                Ok(())
            }
        }
        fn finish(&mut self) -> Result<WriteSummary, RenderError> {
            panic!("a failed sink is never finished")
        }
        fn frames_pushed(&self) -> u64 {
            self.0
        }
    }

    #[test]
    fn the_makers_error_leaves_the_sink_unfinished_and_the_sinks_stops_the_maker() {
        let mut sink = FrameBuffer::new(25.0);
        let failed = push_behind(
            &mut sink,
            |s, f: &RgbImage| s.push(f),
            |batches| {
                batches.send(vec![frame(0)]);
                Err("no more")
            },
        );
        assert!(matches!(failed, Err(PushBehindError::Make("no more"))));

        let mut refusing = Refusing(0);
        let mut sent = 0;
        let failed = push_behind(
            &mut refusing,
            |s, f: &RgbImage| s.push(f),
            |batches| -> Result<(), ()> {
                while batches.send(vec![frame(1)]) {
                    sent += 1;
                }
                Ok(())
            },
        );
        assert!(matches!(
            failed,
            Err(PushBehindError::Sink(RenderError::NoFrames))
        ));
        assert!(sent >= 2);
    }
}
