//! The MP4 container, written as it is made.
//!
//! Samples go to disk as they arrive: into the output's own temporary file (behind `ftyp` and
//! an open `mdat`), or, for an output written in place (standard output, a device, a FIFO),
//! into an anonymous spool file. Only the sample tables (24 bytes a sample) stay in memory. At
//! the end `moov` is built and put *before* the samples, so that players can start at once
//! (fast start): in the temporary file the samples are moved up by the size of `moov` (a
//! copy from the end backwards, one block in memory), from the spool they are copied out
//! after it.
//!
//! The layout is fixed: `ftyp`, `moov` (`mvhd`, the H.264 track, the AAC track), `mdat`; with
//! audio every sample is a chunk of its own, in the order written (video and audio
//! interleaved by time); without audio the video is one chunk. Times are in 90 kHz ticks,
//! the movie's in milliseconds; a sample lasts until the next one of its track, the last as
//! long as the one before it. `stco` becomes `co64`, and the `mdat` header a 64-bit one, only
//! when the file passes 4 GiB.

use std::fs::File;
use std::io::{BufWriter, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use mouthsync_files::OutputFile;
use muxide::codec::{annexb_to_avcc, extract_avc_config, AvcConfig};

use crate::error::RenderError;

/// Media timescale: ticks per second of both tracks.
const MEDIA_TIMESCALE: u32 = 90_000;
/// Movie timescale (`mvhd`, `tkhd`).
const MOVIE_TIMESCALE: u32 = 1000;
/// Bytes of sample data buffered before they go to disk, and the block the final move uses.
const BLOCK: usize = 1 << 16;

fn ftyp() -> Vec<u8> {
    let mut b = Boxes::default();
    b.open(b"ftyp");
    b.bytes(b"isom");
    b.u32(0x200);
    b.bytes(b"isommp41");
    b.close();
    b.out
}

/// Seconds to media ticks, rounded to the nearest.
fn ticks(secs: f64) -> u64 {
    (secs * f64::from(MEDIA_TIMESCALE)).round() as u64
}

/// One sample of a track, 16 bytes (two hours of video and AAC hold half a million).
#[derive(Clone, Copy, Debug)]
struct Sample {
    /// Offset in the sample data (from the first byte after the `mdat` header).
    offset: u64,
    /// Ticks since the track's previous sample (0 for the first), saturated at `u32::MAX`.
    gap: u32,
    /// The size in bytes, and in the top bit whether it is a key frame.
    size_key: u32,
}

const KEY_BIT: u32 = 1 << 31;

impl Sample {
    fn size(&self) -> u32 {
        self.size_key & !KEY_BIT
    }
    fn key(&self) -> bool {
        self.size_key & KEY_BIT != 0
    }
}

/// One track's sample table.
#[derive(Default)]
struct Track {
    samples: Vec<Sample>,
    /// The last sample's time, ticks.
    last_pts: Option<u64>,
}

impl Track {
    /// Appends a sample at `pts` ticks (not before the last one).
    fn push(&mut self, pts: u64, offset: u64, size: u32, key: bool) {
        let gap = self
            .last_pts
            .map_or(0, |l| u32::try_from(pts - l).unwrap_or(u32::MAX));
        self.samples.push(Sample {
            offset,
            gap,
            size_key: size | if key { KEY_BIT } else { 0 },
        });
        self.last_pts = Some(pts);
    }

    /// Each sample's duration: the gap to the next; the last lasts as long as the one before
    /// it (one tick when it is alone).
    fn durations(&self) -> impl Iterator<Item = u32> + '_ {
        let s = &self.samples;
        let gap = |i: usize| s[i + 1].gap;
        (0..s.len()).map(move |i| {
            if i + 1 < s.len() {
                gap(i)
            } else if i > 0 {
                gap(i - 1)
            } else {
                1
            }
        })
    }

    fn media_duration(&self) -> u64 {
        self.durations().map(u64::from).sum()
    }

    fn movie_duration(&self) -> u64 {
        (u128::from(self.media_duration()) * u128::from(MOVIE_TIMESCALE)
            / u128::from(MEDIA_TIMESCALE)) as u64
    }
}

/// Where the sample data is being written.
enum Media {
    /// Into the output's temporary file, after `ftyp` and the open `mdat` header.
    InPlace(BufWriter<File>),
    /// Into an anonymous file, for an output that cannot seek.
    Spool(BufWriter<File>),
}

/// An MP4 of one H.264 track and, optionally, one mono AAC track, written progressively.
pub(crate) struct Container {
    out: OutputFile,
    path: PathBuf,
    media: Media,
    /// Bytes of the file before the sample data (`ftyp` and the `mdat` header) while in place.
    head: u64,
    width: u16,
    height: u16,
    /// Sample rate of the AAC track, if there is one.
    audio_rate: Option<u32>,
    avc: Option<AvcConfig>,
    video: Track,
    audio: Track,
    data_bytes: u64,
}

impl Container {
    /// Starts the MP4 on `out` (whose path, for messages, is `path`).
    pub fn new(
        mut out: OutputFile,
        path: &Path,
        width: u32,
        height: u32,
        audio_rate: Option<u32>,
    ) -> Result<Self, RenderError> {
        let io = |e| RenderError::io(path, e);
        let (Ok(w), Ok(h)) = (u16::try_from(width), u16::try_from(height)) else {
            return Err(RenderError::InvalidDimensions {
                width,
                height,
                reason: "wider or taller than an MP4 sample entry's 65535".into(),
            });
        };
        let (media, head) = match out
            .temp_file()
            .map(File::try_clone)
            .transpose()
            .map_err(io)?
        {
            Some(file) => {
                let mut head = ftyp();
                // An `mdat` of size 0 runs to the end of the file: what the partial file is.
                head.extend_from_slice(&[0, 0, 0, 0]);
                head.extend_from_slice(b"mdat");
                out.write_all(&head).map_err(io)?;
                (
                    Media::InPlace(BufWriter::with_capacity(BLOCK, file)),
                    head.len() as u64,
                )
            }
            None => {
                let spool = tempfile::tempfile().map_err(io)?;
                (Media::Spool(BufWriter::with_capacity(BLOCK, spool)), 0)
            }
        };
        Ok(Self {
            out,
            path: path.to_path_buf(),
            media,
            head,
            width: w,
            height: h,
            audio_rate,
            avc: None,
            video: Track::default(),
            audio: Track::default(),
            data_bytes: 0,
        })
    }

    fn mux_err(&self, what: &str) -> RenderError {
        RenderError::Mux(format!("{}: {what}", self.path.display()))
    }

    fn append(&mut self, data: &[u8]) -> Result<(u64, u32), RenderError> {
        let size = u32::try_from(data.len())
            .ok()
            .filter(|&n| n < KEY_BIT)
            .ok_or_else(|| self.mux_err("sample of 2 GiB or more"))?;
        let w = match &mut self.media {
            Media::InPlace(w) | Media::Spool(w) => w,
        };
        w.write_all(data)
            .map_err(|e| RenderError::io(&self.path, e))?;
        let offset = self.data_bytes;
        self.data_bytes += u64::from(size);
        Ok((offset, size))
    }

    /// Adds an H.264 access unit (Annex B) shown at `pts` seconds. The first must be a key
    /// frame carrying the SPS and PPS.
    pub fn write_video(&mut self, pts: f64, annexb: &[u8], key: bool) -> Result<(), RenderError> {
        let pts = ticks(pts);
        match self.video.samples.last() {
            None => {
                if !key {
                    return Err(self.mux_err("the first video frame is not a key frame"));
                }
                self.avc = Some(
                    extract_avc_config(annexb)
                        .ok_or_else(|| self.mux_err("the first video frame has no SPS/PPS"))?,
                );
            }
            Some(_) if self.video.last_pts.is_some_and(|l| pts <= l) => {
                return Err(self.mux_err("video times do not increase"));
            }
            Some(_) => {}
        }
        let (offset, size) = self.append(&annexb_to_avcc(annexb))?;
        self.video.push(pts, offset, size, key);
        Ok(())
    }

    /// Adds an AAC access unit (ADTS) starting at `pts` seconds.
    pub fn write_audio(&mut self, pts: f64, adts: &[u8]) -> Result<(), RenderError> {
        if self.audio_rate.is_none() {
            return Err(self.mux_err("audio given to an MP4 without an audio track"));
        }
        let pts = ticks(pts);
        if self.audio.last_pts.is_some_and(|l| pts < l) {
            return Err(self.mux_err("audio times decrease"));
        }
        let raw = adts_payload(adts).ok_or_else(|| self.mux_err("malformed ADTS frame"))?;
        let (offset, size) = self.append(raw)?;
        self.audio.push(pts, offset, size, false);
        Ok(())
    }

    /// Writes `moov`, puts the samples after it and closes the output (renamed into place).
    /// Returns the file's size.
    pub fn finish(mut self) -> Result<u64, RenderError> {
        let avc = self
            .avc
            .take()
            .ok_or_else(|| self.mux_err("no video frames"))?;
        let ftyp = ftyp();
        let data = self.data_bytes;
        let mdat_header: u64 = if data + 8 > u64::from(u32::MAX) {
            16
        } else {
            8
        };
        // `moov`'s size depends only on whether the offsets need 64 bits.
        let sized = self.moov(&avc, 0, false).len() as u64;
        let wide = ftyp.len() as u64 + sized + mdat_header + data > u64::from(u32::MAX);
        let moov_len = self.moov(&avc, 0, wide).len() as u64;
        let data_start = ftyp.len() as u64 + moov_len + mdat_header;
        let moov = self.moov(&avc, data_start, wide);
        let mut header = moov;
        if mdat_header == 16 {
            header.extend_from_slice(&1u32.to_be_bytes());
            header.extend_from_slice(b"mdat");
            header.extend_from_slice(&(data + 16).to_be_bytes());
        } else {
            header.extend_from_slice(&((data + 8) as u32).to_be_bytes());
            header.extend_from_slice(b"mdat");
        }
        let bytes = data_start + data;
        let Self {
            mut out,
            path,
            media,
            head,
            ..
        } = self;
        let io = |e| RenderError::io(&path, e);
        match media {
            Media::InPlace(w) => {
                let mut file = w.into_inner().map_err(|e| io(e.into_error()))?;
                move_up(&mut file, head, data_start, data).map_err(io)?;
                file.seek(SeekFrom::Start(ftyp.len() as u64)).map_err(io)?;
                file.write_all(&header).map_err(io)?;
            }
            Media::Spool(w) => {
                let mut spool = w.into_inner().map_err(|e| io(e.into_error()))?;
                spool.rewind().map_err(io)?;
                out.write_all(&ftyp).map_err(io)?;
                out.write_all(&header).map_err(io)?;
                let copied = std::io::copy(&mut spool.take(data), &mut out).map_err(io)?;
                if copied != data {
                    return Err(io(std::io::Error::new(
                        std::io::ErrorKind::UnexpectedEof,
                        "the spooled samples were cut short",
                    )));
                }
            }
        }
        out.finish()?;
        Ok(bytes)
    }

    /// The `moov` box, with the sample data starting at byte `data_start` of the file.
    fn moov(&self, avc: &AvcConfig, data_start: u64, wide: bool) -> Vec<u8> {
        let mut b = Boxes::default();
        let video_dur = self.video.movie_duration();
        let audio_dur = self.audio_rate.map(|_| self.audio.movie_duration());
        let movie_dur = video_dur.max(audio_dur.unwrap_or(0));
        b.open(b"moov");
        mvhd(&mut b, movie_dur, if audio_dur.is_some() { 3 } else { 2 });
        let one_chunk = self.audio_rate.is_none();
        let video = TrakHead {
            id: 1,
            volume: 0,
            size: (self.width, self.height),
            duration: video_dur,
            media_duration: self.video.media_duration(),
            handler: b"vide",
            name: b"VideoHandler",
        };
        trak(
            &mut b,
            &video,
            |b| {
                // Flag 1, then graphics mode and colour: required as they are.
                b.full(b"vmhd", 0, 1);
                b.bytes(&[0; 8]);
                b.close();
            },
            |b| avc1(b, self.width, self.height, avc),
            |b| {
                sample_tables(b, &self.video, data_start, wide, one_chunk);
                let keys: Vec<u32> = (1u32..)
                    .zip(&self.video.samples)
                    .filter_map(|(i, s)| s.key().then_some(i))
                    .collect();
                if !keys.is_empty() {
                    b.full(b"stss", 0, 0);
                    b.u32(keys.len() as u32);
                    for k in keys {
                        b.u32(k);
                    }
                    b.close();
                }
            },
        );
        if let (Some(rate), Some(duration)) = (self.audio_rate, audio_dur) {
            let audio = TrakHead {
                id: 2,
                volume: 0x0100,
                size: (0, 0),
                duration,
                media_duration: self.audio.media_duration(),
                handler: b"soun",
                name: b"SoundHandler",
            };
            trak(
                &mut b,
                &audio,
                |b| {
                    // Balance 0, reserved.
                    b.full(b"smhd", 0, 0);
                    b.bytes(&[0; 4]);
                    b.close();
                },
                |b| mp4a(b, rate),
                |b| sample_tables(b, &self.audio, data_start, wide, false),
            );
        }
        b.close(); // moov
        b.out
    }
}

/// What a `trak` says about itself.
struct TrakHead {
    id: u32,
    volume: u16,
    size: (u16, u16),
    /// In the movie's timescale.
    duration: u64,
    /// In the media's.
    media_duration: u64,
    handler: &'static [u8; 4],
    name: &'static [u8],
}

/// A `trak`: its header boxes, `media_header` (`vmhd`/`smhd`), and in `stbl` a one-entry `stsd`
/// of `entry`, then `tables`.
fn trak(
    b: &mut Boxes,
    head: &TrakHead,
    media_header: impl FnOnce(&mut Boxes),
    entry: impl FnOnce(&mut Boxes),
    tables: impl FnOnce(&mut Boxes),
) {
    b.open(b"trak");
    tkhd(
        b,
        head.id,
        head.volume,
        head.size.0,
        head.size.1,
        head.duration,
    );
    b.open(b"mdia");
    mdhd(b, head.media_duration);
    hdlr(b, head.handler, head.name);
    b.open(b"minf");
    media_header(b);
    dinf(b);
    b.open(b"stbl");
    b.full(b"stsd", 0, 0);
    b.u32(1);
    entry(b);
    b.close();
    tables(b);
    b.close(); // stbl
    b.close(); // minf
    b.close(); // mdia
    b.close(); // trak
}

/// Moves `len` bytes of `file` from offset `from` up to offset `to` (`to >= from`), the
/// last block first so that nothing is overwritten before it is read.
fn move_up(file: &mut File, from: u64, to: u64, len: u64) -> std::io::Result<()> {
    let mut buf = vec![0u8; BLOCK];
    let mut left = len;
    while left > 0 {
        let n = left.min(BLOCK as u64);
        left -= n;
        let chunk = &mut buf[..n as usize];
        file.seek(SeekFrom::Start(from + left))?;
        file.read_exact(chunk)?;
        file.seek(SeekFrom::Start(to + left))?;
        file.write_all(chunk)?;
    }
    Ok(())
}

/// The raw AAC payload of an ADTS frame (its header, and CRC if any, removed).
fn adts_payload(frame: &[u8]) -> Option<&[u8]> {
    if frame.len() < 7 || frame[0] != 0xFF || frame[1] & 0xF6 != 0xF0 {
        return None;
    }
    let header = if frame[1] & 1 == 1 { 7 } else { 9 };
    let len = (usize::from(frame[3] & 3) << 11)
        | (usize::from(frame[4]) << 3)
        | usize::from(frame[5] >> 5);
    (header < len && len <= frame.len()).then(|| &frame[header..len])
}

/// `stts`, `stsc`, `stsz` and `stco`/`co64` of a track.
fn sample_tables(b: &mut Boxes, track: &Track, data_start: u64, wide: bool, one_chunk: bool) {
    let mut runs: Vec<(u32, u32)> = Vec::new();
    for d in track.durations() {
        match runs.last_mut() {
            Some((count, delta)) if *delta == d => *count += 1,
            _ => runs.push((1, d)),
        }
    }
    b.full(b"stts", 0, 0);
    b.u32(runs.len() as u32);
    for (count, delta) in runs {
        b.u32(count);
        b.u32(delta);
    }
    b.close();
    let n = track.samples.len() as u32;
    let chunks: &[Sample] = match (one_chunk, track.samples.first()) {
        (true, Some(first)) => std::slice::from_ref(first),
        _ => &track.samples,
    };
    b.full(b"stsc", 0, 0);
    if chunks.is_empty() {
        b.u32(0);
    } else {
        b.u32(1);
        b.u32(1);
        b.u32(if one_chunk { n } else { 1 });
        b.u32(1);
    }
    b.close();
    b.full(b"stsz", 0, 0);
    b.u32(0);
    b.u32(n);
    for s in &track.samples {
        b.u32(s.size());
    }
    b.close();
    b.full(if wide { b"co64" } else { b"stco" }, 0, 0);
    b.u32(chunks.len() as u32);
    for s in chunks {
        let at = data_start + s.offset;
        if wide {
            b.u64(at);
        } else {
            b.u32(at as u32);
        }
    }
    b.close();
}

fn mvhd(b: &mut Boxes, duration: u64, next_track: u32) {
    let long = duration > u64::from(u32::MAX);
    b.full(b"mvhd", u8::from(long), 0);
    times(b, long);
    b.u32(MOVIE_TIMESCALE);
    duration_field(b, long, duration);
    b.u32(0x0001_0000); // rate 1.0
    b.u16(0x0100); // volume 1.0
    b.bytes(&[0; 10]);
    matrix(b);
    b.bytes(&[0; 24]);
    b.u32(next_track);
    b.close();
}

fn tkhd(b: &mut Boxes, id: u32, volume: u16, width: u16, height: u16, duration: u64) {
    let long = duration > u64::from(u32::MAX);
    // Flags: enabled, in the movie.
    b.full(b"tkhd", u8::from(long), 3);
    times(b, long);
    b.u32(id);
    b.u32(0);
    duration_field(b, long, duration);
    b.bytes(&[0; 12]); // reserved, layer, alternate group
    b.u16(volume);
    b.u16(0);
    matrix(b);
    b.u32(u32::from(width) << 16);
    b.u32(u32::from(height) << 16);
    b.close();
}

fn mdhd(b: &mut Boxes, duration: u64) {
    let long = duration > u64::from(u32::MAX);
    b.full(b"mdhd", u8::from(long), 0);
    times(b, long);
    b.u32(MEDIA_TIMESCALE);
    duration_field(b, long, duration);
    b.u16(0x55C4); // language "und"
    b.u16(0);
    b.close();
}

fn hdlr(b: &mut Boxes, kind: &[u8; 4], name: &[u8]) {
    b.full(b"hdlr", 0, 0);
    b.u32(0);
    b.bytes(kind);
    b.bytes(&[0; 12]);
    b.bytes(name);
    b.bytes(&[0]);
    b.close();
}

fn dinf(b: &mut Boxes) {
    b.open(b"dinf");
    b.full(b"dref", 0, 0);
    b.u32(1);
    // Flag 1: the data is in this file.
    b.full(b"url ", 0, 1);
    b.close();
    b.close();
    b.close();
}

fn avc1(b: &mut Boxes, width: u16, height: u16, avc: &AvcConfig) {
    b.open(b"avc1");
    b.bytes(&[0; 6]);
    b.u16(1); // data reference
    b.bytes(&[0; 16]);
    b.u16(width);
    b.u16(height);
    b.u32(0x0048_0000); // 72 dpi
    b.u32(0x0048_0000);
    b.u32(0);
    b.u16(1); // frames per sample
    b.bytes(&[0; 32]); // compressor name
    b.u16(0x0018); // depth
    b.u16(0xFFFF);
    b.open(b"avcC");
    let (profile, compat, level) = match avc.sps.as_slice() {
        [_, p, c, l, ..] => (*p, *c, *l),
        _ => (0x42, 0, 0x1E),
    };
    b.bytes(&[1, profile, compat, level, 0xFF, 0xE1]);
    b.u16(avc.sps.len() as u16);
    b.bytes(&avc.sps);
    b.bytes(&[1]);
    b.u16(avc.pps.len() as u16);
    b.bytes(&avc.pps);
    b.close();
    b.close();
}

fn mp4a(b: &mut Boxes, rate: u32) {
    b.open(b"mp4a");
    b.bytes(&[0; 6]);
    b.u16(1); // data reference
    b.bytes(&[0; 8]);
    b.u16(1); // channels
    b.u16(16); // sample size
    b.u32(0);
    b.u32(rate << 16);
    // The decoder configuration: AAC-LC (object type 2), the rate's index, one channel.
    let index: u8 = match rate {
        96_000 => 0,
        88_200 => 1,
        64_000 => 2,
        48_000 => 3,
        32_000 => 5,
        24_000 => 6,
        22_050 => 7,
        16_000 => 8,
        12_000 => 9,
        11_025 => 10,
        8_000 => 11,
        7_350 => 12,
        _ => 4, // 44 100
    };
    let asc = [(2 << 3) | (index >> 1), ((index & 1) << 7) | (1 << 3)];
    let decoder_specific = [&[0x05, asc.len() as u8][..], &asc].concat();
    // Object type 0x40 (MPEG-4 audio), stream type 5 (audio) << 2 | 1; no buffer size or
    // bitrates.
    let decoder_config = [&[0x40, 0x15][..], &[0; 11], &decoder_specific].concat();
    let es = [
        &[0, 1, 0][..], // ES id 1, no flags
        &[0x04, decoder_config.len() as u8],
        &decoder_config,
        &[0x06, 0x01, 0x02], // SL config: predefined 2 (MP4)
    ]
    .concat();
    b.full(b"esds", 0, 0);
    b.bytes(&[0x03, es.len() as u8]);
    b.bytes(&es);
    b.close();
    b.close();
}

fn times(b: &mut Boxes, long: bool) {
    // Creation and modification times: 0 (unknown), so that the same input gives the same
    // bytes.
    b.bytes(if long { &[0; 16] } else { &[0; 8] });
}

fn duration_field(b: &mut Boxes, long: bool, duration: u64) {
    if long {
        b.u64(duration);
    } else {
        b.u32(duration as u32);
    }
}

fn matrix(b: &mut Boxes) {
    for v in [0x0001_0000, 0, 0, 0, 0x0001_0000, 0, 0, 0, 0x4000_0000u32] {
        b.u32(v);
    }
}

/// Builds nested boxes: `open` writes a header whose size `close` fills in.
#[derive(Default)]
struct Boxes {
    out: Vec<u8>,
    open: Vec<usize>,
}

impl Boxes {
    fn open(&mut self, kind: &[u8; 4]) {
        self.open.push(self.out.len());
        self.out.extend_from_slice(&[0; 4]);
        self.out.extend_from_slice(kind);
    }

    /// Opens a full box (version and flags).
    fn full(&mut self, kind: &[u8; 4], version: u8, flags: u32) {
        self.open(kind);
        self.u32((u32::from(version) << 24) | (flags & 0x00FF_FFFF));
    }

    fn close(&mut self) {
        if let Some(start) = self.open.pop() {
            // A box over 4 GiB would need 64-bit sizes; `moov` holds 12 to 16 bytes a sample,
            // so it stays far below that for any video that fits its own 32-bit tables.
            let size = u32::try_from(self.out.len() - start).unwrap_or(u32::MAX);
            self.out[start..start + 4].copy_from_slice(&size.to_be_bytes());
        }
    }

    fn bytes(&mut self, b: &[u8]) {
        self.out.extend_from_slice(b);
    }

    fn u16(&mut self, v: u16) {
        self.out.extend_from_slice(&v.to_be_bytes());
    }

    fn u32(&mut self, v: u32) {
        self.out.extend_from_slice(&v.to_be_bytes());
    }

    fn u64(&mut self, v: u64) {
        self.out.extend_from_slice(&v.to_be_bytes());
    }
}
