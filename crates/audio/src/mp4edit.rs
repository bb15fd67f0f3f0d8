//! The edit list of an MP4/M4A audio track: AAC encoders put priming samples (1024 for
//! ffmpeg's, 2112 for Apple's) before the first real sample and pad the end, and say so in the
//! track's edit list (`edts/elst`: where the presentation starts in the media and how long it
//! lasts) or, in iTunes files, in an `iTunSMPB` tag. A decoder that ignores them shifts every
//! sound later by the priming (20–50 ms) and adds its pre-roll as a spurious first sound.

use std::io::{Read, Seek, SeekFrom};

/// Largest `moov` box read (its sample tables grow with the file's length; an hour of AAC is
/// a few MB).
const MAX_MOOV: u64 = 64 << 20;

/// What to present of the decoded audio track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Mp4Trim {
    /// Seconds of decoded audio to drop at the start (the priming).
    pub skip_secs: f64,
    /// Seconds to keep after that (`None`: to the end).
    pub keep_secs: Option<f64>,
}

impl Mp4Trim {
    /// The trim in samples at `rate`.
    pub fn samples(&self, rate: u32) -> (u64, Option<u64>) {
        let at = |s: f64| (s * f64::from(rate)).round().max(0.0) as u64;
        (at(self.skip_secs), self.keep_secs.map(at))
    }
}

/// The boxes directly inside `data`: (type, payload).
fn boxes(mut data: &[u8]) -> Vec<([u8; 4], &[u8])> {
    let mut out = Vec::new();
    while data.len() >= 8 {
        let size = u32::from_be_bytes([data[0], data[1], data[2], data[3]]) as u64;
        let kind = [data[4], data[5], data[6], data[7]];
        let (header, size) = match size {
            1 if data.len() >= 16 => (
                16,
                u64::from_be_bytes([
                    data[8], data[9], data[10], data[11], data[12], data[13], data[14], data[15],
                ]),
            ),
            0 => (8, data.len() as u64),
            s => (8, s),
        };
        if size < header || size > data.len() as u64 {
            break;
        }
        out.push((kind, &data[header as usize..size as usize]));
        data = &data[size as usize..];
    }
    out
}

fn child<'a>(data: &'a [u8], kind: &[u8; 4]) -> Option<&'a [u8]> {
    boxes(data)
        .into_iter()
        .find(|(k, _)| k == kind)
        .map(|(_, p)| p)
}

fn be32(d: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_be_bytes(d.get(at..at + 4)?.try_into().ok()?))
}

fn be64(d: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_be_bytes(d.get(at..at + 8)?.try_into().ok()?))
}

/// The timescale of a full box (`mvhd`, `mdhd`) whose version-0 timescale is at `v0`.
fn timescale(full_box: &[u8]) -> Option<u32> {
    let at = if full_box.first()? == &1 { 20 } else { 12 };
    be32(full_box, at).filter(|&t| t > 0)
}

/// The first media edit of an `elst`: (segment duration in movie units, media time in media
/// units).
fn first_edit(elst: &[u8]) -> Option<(u64, u64)> {
    let v1 = elst.first()? == &1;
    let n = be32(elst, 4)? as usize;
    let size = if v1 { 20 } else { 12 };
    (0..n.min(1024)).find_map(|i| {
        let e = 8 + i * size;
        let (dur, time) = if v1 {
            (be64(elst, e)?, be64(elst, e + 8)? as i64)
        } else {
            (
                u64::from(be32(elst, e)?),
                i64::from(be32(elst, e + 4)? as i32),
            )
        };
        // -1 is an empty edit (a pause before the media starts).
        (time >= 0).then_some((dur, time as u64))
    })
}

/// The `iTunSMPB` tag's priming and content length (samples), from its text
/// ` 00000000 PRIMING PADDING LENGTH …` (hexadecimal).
fn itunsmpb(moov: &[u8]) -> Option<(u64, u64)> {
    let at = moov.windows(8).position(|w| w == b"iTunSMPB")?;
    let rest = &moov[at..];
    let data = rest.windows(4).position(|w| w == b"data")?;
    // `data` box: type and locale (8 bytes), then the text.
    let text = rest.get(data + 12..)?;
    let end = text
        .iter()
        .position(|&b| b == 0)
        .unwrap_or(text.len())
        .min(200);
    let text = std::str::from_utf8(&text[..end]).ok()?;
    let f: Vec<u64> = text
        .split_whitespace()
        .take(4)
        .map(|x| u64::from_str_radix(x, 16))
        .collect::<Result<_, _>>()
        .ok()?;
    (f.len() == 4).then(|| (f[1], f[3]))
}

/// The trim of the first audio track of the `moov` payload.
fn trim_of_moov(moov: &[u8]) -> Option<Mp4Trim> {
    let movie_scale = timescale(child(moov, b"mvhd")?)?;
    let trak = boxes(moov).into_iter().find_map(|(k, trak)| {
        let mdia = child(trak, b"mdia").filter(|_| &k == b"trak")?;
        let hdlr = child(mdia, b"hdlr")?;
        (hdlr.get(8..12)? == b"soun").then_some((trak, mdia))
    });
    let (trak, mdia) = trak?;
    let media_scale = timescale(child(mdia, b"mdhd")?)?;
    if let Some((dur, time)) = child(trak, b"edts")
        .and_then(|e| child(e, b"elst"))
        .and_then(first_edit)
    {
        return Some(Mp4Trim {
            skip_secs: time as f64 / f64::from(media_scale),
            keep_secs: (dur > 0).then(|| dur as f64 / f64::from(movie_scale)),
        });
    }
    let (priming, length) = itunsmpb(moov)?;
    Some(Mp4Trim {
        skip_secs: priming as f64 / f64::from(media_scale),
        keep_secs: (length > 0).then(|| length as f64 / f64::from(media_scale)),
    })
}

/// The trim of an MP4/M4A file read from `r` (its position is left anywhere); `None` when it
/// is not an MP4 or its audio track has no edit and no `iTunSMPB` tag.
pub(crate) fn mp4_trim<R: Read + Seek + ?Sized>(r: &mut R) -> Option<Mp4Trim> {
    let mut pos = 0u64;
    let mut first = true;
    loop {
        r.seek(SeekFrom::Start(pos)).ok()?;
        let mut h = [0u8; 16];
        r.read_exact(&mut h[..8]).ok()?;
        let kind = [h[4], h[5], h[6], h[7]];
        if first && &kind != b"ftyp" {
            return None;
        }
        first = false;
        let (header, size) = match u32::from_be_bytes([h[0], h[1], h[2], h[3]]) {
            1 => {
                r.read_exact(&mut h[8..16]).ok()?;
                (16, be64(&h, 8)?)
            }
            0 => return None,
            s => (8, u64::from(s)),
        };
        if size < header {
            return None;
        }
        if &kind == b"moov" {
            if size - header > MAX_MOOV {
                return None;
            }
            let mut moov = vec![0u8; (size - header) as usize];
            r.read_exact(&mut moov).ok()?;
            return trim_of_moov(&moov);
        }
        pos = pos.checked_add(size)?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mp4box(kind: &[u8; 4], payload: &[u8]) -> Vec<u8> {
        let mut v = ((payload.len() + 8) as u32).to_be_bytes().to_vec();
        v.extend(kind);
        v.extend(payload);
        v
    }

    fn moov(elst: Option<Vec<u8>>) -> Vec<u8> {
        let mut mvhd = vec![0u8; 100];
        mvhd[12..16].copy_from_slice(&1000u32.to_be_bytes());
        let mut mdhd = vec![0u8; 24];
        mdhd[12..16].copy_from_slice(&44_100u32.to_be_bytes());
        let mut hdlr = vec![0u8; 24];
        hdlr[8..12].copy_from_slice(b"soun");
        let mdia = [mp4box(b"mdhd", &mdhd), mp4box(b"hdlr", &hdlr)].concat();
        let mut trak = mp4box(b"tkhd", &[0u8; 84]);
        if let Some(e) = elst {
            trak.extend(mp4box(b"edts", &mp4box(b"elst", &e)));
        }
        trak.extend(mp4box(b"mdia", &mdia));
        [mp4box(b"mvhd", &mvhd), mp4box(b"trak", &trak)].concat()
    }

    #[test]
    fn the_first_media_edit_sets_priming_and_length() {
        // An empty edit, then 2.978 s from media sample 1024 (ffmpeg's AAC priming).
        let mut elst = vec![0u8; 8];
        elst[7] = 2;
        elst.extend(500u32.to_be_bytes());
        elst.extend((-1i32).to_be_bytes());
        elst.extend(0x0001_0000u32.to_be_bytes());
        elst.extend(2978u32.to_be_bytes());
        elst.extend(1024i32.to_be_bytes());
        elst.extend(0x0001_0000u32.to_be_bytes());
        let file = [
            mp4box(b"ftyp", b"M4A \0\0\0\0"),
            mp4box(b"mdat", &[0u8; 300]),
            mp4box(b"moov", &moov(Some(elst))),
        ]
        .concat();
        let t = mp4_trim(&mut std::io::Cursor::new(file)).unwrap();
        assert_eq!(t.samples(44_100), (1024, Some(131_330)));
        // No edit, no tag: nothing to trim; not an MP4: nothing either.
        let plain = [mp4box(b"ftyp", b"isom"), mp4box(b"moov", &moov(None))].concat();
        assert_eq!(mp4_trim(&mut std::io::Cursor::new(plain)), None);
        assert_eq!(
            mp4_trim(&mut std::io::Cursor::new(b"RIFF....WAVE".to_vec())),
            None
        );
    }

    #[test]
    fn itunes_priming_is_read_from_its_tag() {
        let mut m = moov(None);
        let mut tag = b"----".to_vec();
        tag.extend(b"....mean....com.apple.iTunes....nameiTunSMPB");
        tag.extend(mp4box(
            b"data",
            b"\0\0\0\x01\0\0\0\0 00000000 00000840 000001CA 000000000001F400 00000000",
        ));
        m.extend(mp4box(b"udta", &tag));
        let t = trim_of_moov(&m).unwrap();
        assert_eq!(t.samples(44_100), (2112, Some(128_000)));
    }
}
