//! MP4 / GIF / PNG writers: round trips, durations, atomic output, typed errors.

use std::path::{Path, PathBuf};
use std::process::Command;

use image::{Rgb, RgbImage};
use mouthsync_render::{
    FrameSink, GifWriter, PngSequenceWriter, RenderError, Soundtrack, VideoConfig, VideoWriter,
};

const W: u32 = 360;
const H: u32 = 288;

/// Frame `k`: a blue-grey background with a red square moving right by 2 px per frame
/// and a fixed green bar at the bottom.
fn frame(k: u32) -> RgbImage {
    RgbImage::from_fn(W, H, |x, y| {
        if y >= 240 {
            Rgb([40, 190, 60])
        } else if (40 + 2 * k..100 + 2 * k).contains(&x) && (60..120).contains(&y) {
            Rgb([210, 30, 40])
        } else {
            Rgb([70, 110, 150])
        }
    })
}

fn mean_rgb(img: &RgbImage, x0: u32, y0: u32, w: u32, h: u32) -> [f32; 3] {
    let mut m = [0f32; 3];
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            for (acc, &v) in m.iter_mut().zip(&img.get_pixel(x, y).0) {
                *acc += f32::from(v);
            }
        }
    }
    m.map(|v| v / (w * h) as f32)
}

fn close(a: [f32; 3], b: [u8; 3], tol: f32) -> bool {
    (0..3).all(|c| (a[c] - f32::from(b[c])).abs() <= tol)
}

/// 440 Hz tone from `onset` seconds on, silence before.
fn tone(secs: f64, rate: u32, onset: f64) -> Vec<f32> {
    let n = (secs * f64::from(rate)).round() as usize;
    let start = (onset * f64::from(rate)).round() as usize;
    (0..n)
        .map(|i| {
            if i < start {
                0.0
            } else {
                (0.4 * (i as f64 * 440.0 * std::f64::consts::TAU / f64::from(rate)).sin()) as f32
            }
        })
        .collect()
}

/// The boxes directly inside `data`, as (type, payload).
fn boxes(data: &[u8]) -> Vec<([u8; 4], &[u8])> {
    let mut out = Vec::new();
    let mut p = 0;
    while p + 8 <= data.len() {
        let size = u32::from_be_bytes(data[p..p + 4].try_into().unwrap()) as usize;
        let kind: [u8; 4] = data[p + 4..p + 8].try_into().unwrap();
        let (hdr, size) = if size == 1 {
            (
                16,
                u64::from_be_bytes(data[p + 8..p + 16].try_into().unwrap()) as usize,
            )
        } else {
            (8, size)
        };
        if size < hdr || p + size > data.len() {
            break;
        }
        out.push((kind, &data[p + hdr..p + size]));
        p += size;
    }
    out
}

/// The payload of the first box along `path` (types, outermost first) inside `data`.
fn find_box<'a>(data: &'a [u8], path: &[&[u8; 4]]) -> Option<&'a [u8]> {
    let (first, rest) = path.split_first()?;
    let inner = boxes(data).into_iter().find(|b| &b.0 == *first)?.1;
    if rest.is_empty() {
        Some(inner)
    } else {
        find_box(inner, rest)
    }
}

/// The big-endian `u32`s of a full box's table after its version, flags and entry count.
fn table(payload: &[u8], skip: usize) -> Vec<u32> {
    payload[skip..]
        .chunks_exact(4)
        .map(|c| u32::from_be_bytes(c.try_into().unwrap()))
        .collect()
}

/// Minimal ISO-BMFF walk: (`mvhd` duration in s, per-track `mdhd` durations in s, handler).
fn mp4_durations(bytes: &[u8]) -> (f64, Vec<(String, f64)>) {
    fn full_duration(payload: &[u8], mvhd: bool) -> f64 {
        let _ = mvhd;
        let version = payload[0];
        let (ts, dur) = if version == 1 {
            (
                u32::from_be_bytes(payload[20..24].try_into().unwrap()),
                u64::from_be_bytes(payload[24..32].try_into().unwrap()),
            )
        } else {
            (
                u32::from_be_bytes(payload[12..16].try_into().unwrap()),
                u64::from(u32::from_be_bytes(payload[16..20].try_into().unwrap())),
            )
        };
        dur as f64 / f64::from(ts)
    }
    let top = boxes(bytes);
    let moov = top.iter().find(|b| &b.0 == b"moov").expect("moov").1;
    let mut movie = 0.0;
    let mut tracks = Vec::new();
    for (kind, payload) in boxes(moov) {
        if &kind == b"mvhd" {
            movie = full_duration(payload, true);
        }
        if &kind == b"trak" {
            let mdia = boxes(payload)
                .into_iter()
                .find(|b| &b.0 == b"mdia")
                .expect("mdia")
                .1;
            let parts = boxes(mdia);
            let mdhd = parts.iter().find(|b| &b.0 == b"mdhd").expect("mdhd").1;
            let hdlr = parts.iter().find(|b| &b.0 == b"hdlr").expect("hdlr").1;
            let handler = String::from_utf8_lossy(&hdlr[8..12]).into_owned();
            tracks.push((handler, full_duration(mdhd, false)));
        }
    }
    (movie, tracks)
}

/// ffprobe's report on the file; `None` when ffprobe is not installed (the built-in parser's
/// checks then stand alone). A file that ffprobe is there to read but rejects fails the test.
fn ffprobe(path: &Path, entries: &str) -> Option<String> {
    let out = match Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-show_entries",
            entries,
            "-of",
            "default=nw=1",
        ])
        .arg(path)
        .output()
    {
        Ok(out) => out,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => panic!("ffprobe could not be run: {e}"),
    };
    assert!(
        out.status.success() && out.stderr.is_empty(),
        "ffprobe rejects {}: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

fn no_leftovers(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect()
}

#[test]
fn mp4_round_trip_with_tone() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.mp4");
    let rate = 44_100;
    let audio = tone(2.0, rate, 0.5);
    let mut w = VideoWriter::create(
        &path,
        W,
        H,
        &VideoConfig::default(),
        Some(Soundtrack {
            samples: &audio,
            sample_rate: rate,
        }),
    )
    .unwrap();
    assert_eq!(w.target_frames(), Some(50));
    for k in 0..50 {
        w.push(&frame(k)).unwrap();
    }
    assert!(!path.exists(), "nothing under the final name before finish");
    let summary = w.finish().unwrap();
    assert_eq!(summary.frames, 50);
    assert_eq!((summary.padded, summary.dropped), (0, 0));
    assert_eq!(
        no_leftovers(dir.path()),
        vec![path.clone()],
        "temporary file renamed"
    );

    // Picture content survives: decode with the project's own decoder.
    let video = mouthsync_video::decode_mp4(&path).unwrap();
    assert_eq!(video.frames.len(), 50);
    assert_eq!((video.width, video.height), (W, H));
    assert!((video.fps - 25.0).abs() < 1e-6);
    for k in [0usize, 17, 49] {
        let f = &video.frames[k];
        let sx = 40 + 2 * k as u32;
        assert!(
            close(mean_rgb(f, sx + 10, 70, 40, 40), [210, 30, 40], 8.0),
            "square in frame {k}"
        );
        assert!(
            close(mean_rgb(f, 10, 250, 300, 30), [40, 190, 60], 6.0),
            "bar in frame {k}"
        );
        assert!(
            close(mean_rgb(f, 250, 150, 80, 60), [70, 110, 150], 6.0),
            "background in {k}"
        );
    }

    // Container durations: video exactly 2 s, audio within one frame of it.
    let bytes = std::fs::read(&path).unwrap();
    let (movie, tracks) = mp4_durations(&bytes);
    let vid = tracks
        .iter()
        .find(|t| t.0 == "vide")
        .expect("video track")
        .1;
    let aud = tracks
        .iter()
        .find(|t| t.0 == "soun")
        .expect("audio track")
        .1;
    assert!((vid - 2.0).abs() < 1e-3, "video {vid}");
    assert!((aud - 2.0).abs() < 0.04, "audio {aud}");
    assert!((movie - 2.0).abs() < 0.04, "movie {movie}");

    // The soundtrack decodes (symphonia, no ffmpeg) to the tone, in sync.
    let decoded = mouthsync_audio::decode_file(&path).unwrap();
    assert_eq!(decoded.sample_rate, rate);
    let s = &decoded.samples;
    assert!((s.len() as f64 / f64::from(rate) - 2.0).abs() < 0.04);
    let onset = s.iter().position(|v| v.abs() > 0.1).unwrap() as f64 / f64::from(rate);
    assert!(
        (onset - 0.5).abs() < 0.005,
        "tone onset at {onset} s (expected 0.5 s)"
    );
    let seg = &s[(0.8 * f64::from(rate)) as usize..(1.8 * f64::from(rate)) as usize];
    let crossings = seg.windows(2).filter(|p| p[0] < 0.0 && p[1] >= 0.0).count();
    assert!(
        (crossings as i64 - 440).abs() <= 3,
        "{crossings} cycles in 1 s"
    );
    let rms = (seg.iter().map(|v| v * v).sum::<f32>() / seg.len() as f32).sqrt();
    assert!((rms - 0.4 / 2f32.sqrt()).abs() < 0.03, "rms {rms}");

    // ffprobe, where installed, agrees.
    if let Some(out) = ffprobe(&path, "format=duration:stream=codec_name,profile,nb_frames") {
        assert!(out.contains("codec_name=h264"), "{out}");
        assert!(out.contains("codec_name=aac"), "{out}");
        assert!(out.contains("profile=Constrained Baseline"), "{out}");
        assert!(out.contains("nb_frames=50"), "{out}");
        let dur: f64 = out
            .lines()
            .find_map(|l| l.strip_prefix("duration="))
            .and_then(|v| v.parse().ok())
            .expect("duration");
        assert!((dur - 2.0).abs() < 0.04, "ffprobe duration {dur}");
    } else {
        eprintln!("ffprobe not available: container check done by the built-in parser only");
    }
}

#[test]
fn mp4_video_is_padded_or_trimmed_to_the_audio() {
    let dir = tempfile::tempdir().unwrap();
    let rate = 16_000;
    let audio = tone(1.5, rate, 0.0);
    let track = Soundtrack {
        samples: &audio,
        sample_rate: rate,
    };
    let cfg = VideoConfig::default();
    // Too few frames: the last one is repeated.
    let p1 = dir.path().join("short.mp4");
    let mut w = VideoWriter::create(&p1, W, H, &cfg, Some(track)).unwrap();
    for k in 0..20 {
        w.push(&frame(k)).unwrap();
    }
    let s = w.finish().unwrap();
    assert_eq!((s.frames, s.padded, s.dropped), (38, 18, 0));
    let v = mouthsync_video::decode_mp4(&p1).unwrap();
    assert_eq!(v.frames.len(), 38);
    assert!(close(
        mean_rgb(&v.frames[37], 40 + 2 * 19 + 10, 70, 40, 40),
        [210, 30, 40],
        8.0
    ));
    // Too many: the excess is dropped.
    let p2 = dir.path().join("long.mp4");
    let mut w = VideoWriter::create(&p2, W, H, &cfg, Some(track)).unwrap();
    for k in 0..60 {
        w.push(&frame(k)).unwrap();
    }
    let s = w.finish().unwrap();
    assert_eq!((s.frames, s.padded, s.dropped), (38, 0, 22));
    let (movie, tracks) = mp4_durations(&std::fs::read(&p2).unwrap());
    let aud = tracks.iter().find(|t| t.0 == "soun").unwrap().1;
    // The movie lasts as long as its longest track: here the AAC track's whole 1024-sample
    // units (1.536 s) run past the 38 frames (1.52 s).
    assert!(
        (movie - aud.max(1.52)).abs() < 1e-3 && (aud - 1.5).abs() < 0.04,
        "{movie} {aud}"
    );
    assert_eq!(mouthsync_video::decode_mp4(&p2).unwrap().frames.len(), 38);
    // An odd sample rate is resampled (to 22.05 kHz) and still lasts as long.
    let p3 = dir.path().join("odd_rate.mp4");
    let odd = tone(1.0, 21_000, 0.0);
    let mut w = VideoWriter::create(
        &p3,
        W,
        H,
        &cfg,
        Some(Soundtrack {
            samples: &odd,
            sample_rate: 21_000,
        }),
    )
    .unwrap();
    w.push(&frame(0)).unwrap();
    let s = w.finish().unwrap();
    assert_eq!(s.frames, 25);
    let a = mouthsync_audio::decode_file(&p3).unwrap();
    assert_eq!(a.sample_rate, 22_050);
    assert!((a.samples.len() as f64 / 22_050.0 - 1.0).abs() < 0.05);
}

#[test]
fn mp4_without_audio_keeps_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("silent.mp4");
    let mut w = VideoWriter::create(&path, W, H, &VideoConfig::default(), None).unwrap();
    assert_eq!(w.target_frames(), None);
    for k in 0..7 {
        w.push(&frame(k)).unwrap();
    }
    assert_eq!(w.finish().unwrap().frames, 7);
    assert_eq!(mouthsync_video::decode_mp4(&path).unwrap().frames.len(), 7);
}

/// A textured frame, so that every sample is kilobytes and the file's growth shows.
fn busy_frame(k: u32) -> RgbImage {
    RgbImage::from_fn(W, H, |x, y| {
        Rgb([
            ((x * 7 + k * 3) ^ y) as u8,
            ((x * y + k) % 251) as u8,
            (y * 5 + x / 3 + k) as u8,
        ])
    })
}

/// The size of the writer's temporary file in `dir` (there is exactly one).
fn partial_size(dir: &Path) -> u64 {
    let partial: Vec<PathBuf> = no_leftovers(dir)
        .into_iter()
        .filter(|p| p.to_string_lossy().contains(".partial"))
        .collect();
    assert_eq!(partial.len(), 1, "{partial:?}");
    std::fs::metadata(&partial[0]).unwrap().len()
}

/// Writes `frames` busy frames over `secs` of a tone to `path`.
fn write_busy(path: &Path, secs: f64, frames: u32, mut each: impl FnMut(u32)) -> u64 {
    let rate = 16_000;
    let audio = tone(secs, rate, 0.0);
    let track = Soundtrack {
        samples: &audio,
        sample_rate: rate,
    };
    let mut w = VideoWriter::create(path, W, H, &VideoConfig::default(), Some(track)).unwrap();
    for k in 0..frames {
        w.push(&busy_frame(k)).unwrap();
        each(k);
    }
    w.finish().unwrap().bytes
}

#[test]
fn mp4_samples_reach_the_disk_as_they_are_made() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.mp4");
    let mut sizes = Vec::new();
    let bytes = write_busy(&path, 12.0, 300, |k| {
        if (k + 1) % 60 == 0 {
            sizes.push(partial_size(dir.path()));
        }
    });
    let file = std::fs::read(&path).unwrap();
    assert_eq!(file.len() as u64, bytes);
    let top = boxes(&file);
    let kinds: Vec<&[u8; 4]> = top.iter().map(|b| &b.0).collect();
    assert_eq!(kinds, [b"ftyp", b"moov", b"mdat"], "fast start layout");
    let (ftyp, moov, mdat) = (top[0].1.len() + 8, top[1].1.len() + 8, top[2].1.len());
    assert!(
        mdat > 16 << 16,
        "samples of {mdat} bytes are too few to see growth"
    );
    // The file grows with every frame, and before `finish` everything but the last write
    // buffer (64 KiB) and the audio of the last frame is on disk.
    assert!(sizes.windows(2).all(|p| p[1] > p[0]), "{sizes:?}");
    let before_finish = *sizes.last().unwrap();
    assert!(
        before_finish + (1 << 16) + 4096 >= mdat as u64,
        "{before_finish} bytes on disk of {mdat} bytes of samples"
    );

    // The tables describe the samples: both tracks' sizes add up to `mdat`, every chunk
    // starts inside it, the first right after its header.
    let data_start = (ftyp + moov + 8) as u64;
    let mut total = 0u64;
    let mut first = u64::MAX;
    for trak in boxes(top[1].1).into_iter().filter(|b| &b.0 == b"trak") {
        let stbl = find_box(trak.1, &[b"mdia", b"minf", b"stbl"]).unwrap();
        let sizes = table(find_box(stbl, &[b"stsz"]).unwrap(), 12);
        let offsets = table(find_box(stbl, &[b"stco"]).unwrap(), 8);
        assert_eq!(sizes.len(), offsets.len(), "a chunk per sample");
        total += sizes.iter().map(|&s| u64::from(s)).sum::<u64>();
        for (&o, &s) in offsets.iter().zip(&sizes) {
            let o = u64::from(o);
            assert!(o >= data_start && o + u64::from(s) <= data_start + mdat as u64);
            first = first.min(o);
        }
    }
    assert_eq!(total, mdat as u64);
    assert_eq!(first, data_start);

    // And it decodes back: every frame, the whole soundtrack.
    assert_eq!(
        mouthsync_video::decode_mp4(&path).unwrap().frames.len(),
        300
    );
    let a = mouthsync_audio::decode_file(&path).unwrap();
    assert!((a.samples.len() as f64 / 16_000.0 - 12.0).abs() < 0.07);
}

#[test]
fn mp4_to_a_fifo_is_the_same_file() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.mp4");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("mkfifo not available: the spooled path is not checked");
        return;
    }
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read(fifo).unwrap())
    };
    let bytes = write_busy(&fifo, 3.0, 75, |_| {});
    let piped = reader.join().unwrap();
    assert_eq!(piped.len() as u64, bytes);
    let plain = dir.path().join("plain.mp4");
    write_busy(&plain, 3.0, 75, |_| {});
    assert!(
        piped == std::fs::read(&plain).unwrap(),
        "written through a FIFO (samples spooled, then copied after moov), the MP4 is the file's"
    );
}

#[test]
fn bad_input_gives_typed_errors_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = VideoConfig::default();
    // Unwritable: the parent is a regular file (a missing directory would be created).
    let file = dir.path().join("plain");
    std::fs::write(&file, b"x").unwrap();
    let missing = file.join("out.mp4");
    assert!(matches!(
        VideoWriter::create(&missing, W, H, &cfg, None),
        Err(RenderError::Io { .. })
    ));
    std::fs::remove_file(&file).unwrap();
    // A directory where the file should go.
    assert!(matches!(
        VideoWriter::create(dir.path(), W, H, &cfg, None),
        Err(RenderError::BadOutputPath { .. })
    ));
    // Read-only directory (skipped when running as root, which may write anyway).
    let ro = dir.path().join("ro");
    std::fs::create_dir(&ro).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    if std::fs::write(ro.join("probe"), b"x").is_err() {
        assert!(matches!(
            VideoWriter::create(&ro.join("x.mp4"), W, H, &cfg, None),
            Err(RenderError::Io { .. })
        ));
        assert!(matches!(
            GifWriter::create(&ro.join("x.gif"), 25.0, None),
            Err(RenderError::Io { .. })
        ));
    }
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
    let _ = std::fs::remove_file(ro.join("probe"));
    std::fs::remove_dir(&ro).unwrap();
    // Odd or zero dimensions.
    let p = dir.path().join("odd.mp4");
    assert!(matches!(
        VideoWriter::create(&p, 361, 288, &cfg, None),
        Err(RenderError::InvalidDimensions { .. })
    ));
    assert!(matches!(
        VideoWriter::create(&p, 0, 288, &cfg, None),
        Err(RenderError::InvalidDimensions { .. })
    ));
    // Broken soundtracks.
    for (samples, rate) in [
        (vec![], 44_100),
        (vec![f32::NAN; 10], 44_100),
        (vec![0.0; 10], 10),
    ] {
        let r = VideoWriter::create(
            &p,
            W,
            H,
            &cfg,
            Some(Soundtrack {
                samples: &samples,
                sample_rate: rate,
            }),
        );
        assert!(matches!(r, Err(RenderError::InvalidAudio(_))), "{rate}");
    }
    // Bad frame rate.
    let bad_fps = VideoConfig {
        fps: 0.0,
        ..VideoConfig::default()
    };
    assert!(matches!(
        VideoWriter::create(&p, W, H, &bad_fps, None),
        Err(RenderError::InvalidConfig(_))
    ));
    // Zero frames: finish fails, nothing is left behind.
    let w = VideoWriter::create(&p, W, H, &cfg, None).unwrap();
    assert!(matches!(w.finish(), Err(RenderError::NoFrames)));
    let mut g = GifWriter::create(&dir.path().join("empty.gif"), 25.0, None).unwrap();
    assert!(matches!(
        FrameSink::finish(&mut g),
        Err(RenderError::NoFrames)
    ));
    assert!(matches!(
        FrameSink::finish(&mut g),
        Err(RenderError::Finished)
    ));
    assert!(matches!(g.push(&frame(0)), Err(RenderError::Finished)));
    drop(g);
    let mut s = PngSequenceWriter::create(&dir.path().join("frames"), 25.0).unwrap();
    assert!(matches!(
        FrameSink::finish(&mut s),
        Err(RenderError::NoFrames)
    ));
    drop(s);
    // A frame of the wrong size.
    let mut w = VideoWriter::create(&p, W, H, &cfg, None).unwrap();
    assert!(matches!(
        w.push(&RgbImage::new(100, 100)),
        Err(RenderError::FrameSize { .. })
    ));
    // Dropped without finish: the temporary file disappears.
    w.push(&frame(0)).unwrap();
    drop(w);
    assert!(
        no_leftovers(dir.path()).is_empty(),
        "{:?}",
        no_leftovers(dir.path())
    );
}

#[test]
fn gif_is_readable_with_the_right_timing() {
    use image::AnimationDecoder;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("anim.gif");
    let mut g = GifWriter::create(&path, 25.0, None).unwrap();
    for k in 0..10 {
        g.push(&frame(k)).unwrap();
    }
    let s = g.finish().unwrap();
    assert_eq!(s.frames, 10);
    let file = std::io::BufReader::new(std::fs::File::open(&path).unwrap());
    let frames = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 10);
    for (k, f) in frames.iter().enumerate() {
        let (num, den) = f.delay().numer_denom_ms();
        assert_eq!(num / den, 40, "40 ms per frame at 25 fps");
        let rgb = image::DynamicImage::ImageRgba8(f.buffer().clone()).into_rgb8();
        assert_eq!(rgb.dimensions(), (W, H));
        let sx = 40 + 2 * k as u32;
        assert!(close(
            mean_rgb(&rgb, sx + 10, 70, 40, 40),
            [210, 30, 40],
            12.0
        ));
        assert!(close(mean_rgb(&rgb, 10, 250, 300, 30), [40, 190, 60], 12.0));
    }
    // 30 fps: delays alternate 3/4 cs so the total stays exact.
    let path30 = dir.path().join("anim30.gif");
    let mut g = GifWriter::create(&path30, 30.0, Some(20)).unwrap();
    for k in 0..30 {
        g.push(&frame(k)).unwrap();
    }
    g.finish().unwrap();
    let file = std::io::BufReader::new(std::fs::File::open(&path30).unwrap());
    let total: u32 = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap()
        .iter()
        .map(|f| {
            let (n, d) = f.delay().numer_denom_ms();
            n / d
        })
        .sum();
    assert_eq!(total, 1000);
}

#[test]
fn png_sequence_is_readable_and_replaces_an_earlier_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("frames");
    let mut s = PngSequenceWriter::create(&out, 25.0).unwrap();
    for k in 0..5 {
        s.push(&frame(k)).unwrap();
    }
    assert!(!out.exists(), "the directory appears only on finish");
    let sum = s.finish().unwrap();
    assert_eq!(sum.frames, 5);
    for k in 0..5u32 {
        let img = image::open(out.join(format!("frame_{k:05}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(img, frame(k), "PNG is lossless");
    }
    // Writing a shorter sequence into the same directory replaces the old one.
    let mut s = PngSequenceWriter::create(&out, 25.0).unwrap();
    for k in 0..2 {
        s.push(&frame(k + 10)).unwrap();
    }
    s.finish().unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["frame_00000.png", "frame_00001.png"]);
    assert_eq!(
        image::open(out.join("frame_00001.png")).unwrap().to_rgb8(),
        frame(11)
    );
    // A directory with foreign files is refused.
    std::fs::write(out.join("notes.txt"), b"keep me").unwrap();
    assert!(matches!(
        PngSequenceWriter::create(&out, 25.0),
        Err(RenderError::BadOutputPath { .. })
    ));
    // A file where the directory should be is refused.
    let file = dir.path().join("file");
    std::fs::write(&file, b"x").unwrap();
    assert!(matches!(
        PngSequenceWriter::create(&file, 25.0),
        Err(RenderError::BadOutputPath { .. })
    ));
    // Mixed frame sizes are refused.
    let mut s = PngSequenceWriter::create(&dir.path().join("mixed"), 25.0).unwrap();
    s.push(&frame(0)).unwrap();
    assert!(matches!(
        s.push(&RgbImage::new(10, 10)),
        Err(RenderError::FrameSize { .. })
    ));
}

#[test]
fn a_file_ffprobe_rejects_fails_the_check() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.mp4");
    // Bytes of no format at all under an `.mp4` name.
    std::fs::write(
        &path,
        (0..3000u32)
            .map(|i| (i * 7919 % 251) as u8)
            .collect::<Vec<u8>>(),
    )
    .unwrap();
    let probe = std::panic::catch_unwind(|| ffprobe(&path, "format=duration"));
    match probe {
        // ffprobe is installed: the rejection must fail the check, not pass as "not there".
        Err(_) => {}
        Ok(None) => eprintln!("ffprobe not installed: its rejection cannot be exercised here"),
        Ok(Some(out)) => panic!("ffprobe accepted a broken file: {out}"),
    }
}
