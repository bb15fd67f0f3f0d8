//! Decoding: known samples from WAVs written here, and errors (never panics) on bad files.

mod common;

use common::{grid_flac, wav_bytes, wav_f32, wav_int, Lcg};
use mouthsync_audio::{decode_bytes, decode_file, decode_reader, AudioError};

fn write(dir: &std::path::Path, name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).expect("write test file");
    p
}

/// Integer values spanning the range of `bits`, including both extremes.
fn ramp_values(bits: u32, n: usize) -> Vec<i32> {
    let max = ((1i64 << (bits - 1)) - 1) as f64;
    let min = -(1i64 << (bits - 1));
    let mut v: Vec<i32> = (0..n)
        .map(|i| ((i as f64 / (n - 1) as f64) * 2.0 - 1.0) * max)
        .map(|x| x.round() as i32)
        .collect();
    v[0] = min as i32;
    v.push(0);
    v.push(1);
    v.push(-1);
    v
}

#[test]
fn wav_integer_depths_decode_to_known_samples() {
    let dir = tempfile::tempdir().expect("tempdir");
    for bits in [8u16, 16, 24, 32] {
        let ints = ramp_values(u32::from(bits), 1001);
        let path = write(
            dir.path(),
            &format!("pcm{bits}.wav"),
            &wav_int(bits, 1, 22_050, &ints),
        );
        let audio = decode_file(&path).unwrap_or_else(|e| panic!("{bits}-bit: {e}"));
        assert_eq!(audio.sample_rate, 22_050, "{bits}-bit rate");
        assert_eq!(audio.samples.len(), ints.len(), "{bits}-bit length");
        let scale = (1u64 << (bits - 1)) as f64;
        for (i, (&got, &want)) in audio.samples.iter().zip(&ints).enumerate() {
            let want = (f64::from(want) / scale) as f32;
            assert!(
                (got - want).abs() <= 1e-7,
                "{bits}-bit sample {i}: got {got}, want {want}"
            );
        }
        // 16-bit samples must come back exactly as s/32768, the HTK integer units.
        if bits == 16 {
            for (&got, &want) in audio.samples.iter().zip(&ints) {
                assert_eq!(got * 32768.0, want as f32);
            }
        }
    }
}

#[test]
fn wav_float32_decodes_exactly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let values: Vec<f32> = (0..500).map(|i| ((i as f32) * 0.013).sin() * 0.9).collect();
    let path = write(dir.path(), "f32.wav", &wav_f32(1, 48_000, &values));
    let audio = decode_file(&path).expect("decode float wav");
    assert_eq!(audio.sample_rate, 48_000);
    assert_eq!(audio.samples, values);
}

#[test]
fn stereo_and_multichannel_are_averaged() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Stereo 16-bit: left = i*10, right = -i*4  -> mono (6i/2)/32768 = 3i/32768.
    let n = 300;
    let mut inter = Vec::new();
    for i in 0..n {
        inter.push(i * 10);
        inter.push(-i * 4);
    }
    let path = write(dir.path(), "stereo.wav", &wav_int(16, 2, 16_000, &inter));
    let audio = decode_file(&path).expect("decode stereo");
    assert_eq!(audio.samples.len(), n as usize);
    for (i, &x) in audio.samples.iter().enumerate() {
        let want = (3 * i) as f32 / 32768.0;
        assert!((x - want).abs() < 1e-7, "frame {i}: {x} vs {want}");
    }
    // Three channels of float.
    let mut inter = Vec::new();
    for i in 0..100 {
        let f = i as f32 / 100.0;
        inter.extend_from_slice(&[f, 0.5, -f * 0.5]);
    }
    let path = write(dir.path(), "three.wav", &wav_f32(3, 8_000, &inter));
    let audio = decode_file(&path).expect("decode 3 channels");
    assert_eq!(audio.samples.len(), 100);
    for (i, &x) in audio.samples.iter().enumerate() {
        let f = i as f64 / 100.0;
        let want = (f + 0.5 - f * 0.5) / 3.0;
        assert!(
            (f64::from(x) - want).abs() < 1e-6,
            "frame {i}: {x} vs {want}"
        );
    }
}

#[test]
fn bytes_and_reader_variants_match_file() {
    let ints: Vec<i32> = (0..800).map(|i| (i * 37 % 2000) - 1000).collect();
    let bytes = wav_int(16, 1, 16_000, &ints);
    let a = decode_bytes(bytes.clone(), "<mem>", Some("wav")).expect("bytes");
    let b = decode_reader(std::io::Cursor::new(bytes.clone()), "<stdin>", None).expect("reader");
    assert_eq!(a, b);
    assert_eq!(a.samples.len(), 800);
    assert!((a.duration_secs() - 0.05).abs() < 1e-12);
    // Named in errors.
    let e = decode_bytes(b"hello".to_vec(), "<stdin>", None).expect_err("text is not audio");
    assert!(e.to_string().contains("<stdin>"), "{e}");
    let e = decode_bytes(Vec::new(), "<stdin>", None).expect_err("empty");
    assert!(matches!(e, AudioError::EmptyFile { .. }), "{e:?}");
}

#[test]
fn missing_empty_text_and_garbage_files_are_errors() {
    let dir = tempfile::tempdir().expect("tempdir");

    let missing = dir.path().join("nope.wav");
    let e = decode_file(&missing).expect_err("missing");
    assert!(matches!(e, AudioError::NotFound { .. }), "{e:?}");
    assert!(e.to_string().contains("nope.wav"), "{e}");

    let empty = write(dir.path(), "empty.wav", b"");
    let e = decode_file(&empty).expect_err("empty");
    assert!(matches!(e, AudioError::EmptyFile { .. }), "{e:?}");
    assert!(e.to_string().contains("empty.wav"), "{e}");

    let text = write(
        dir.path(),
        "readme.wav",
        b"This is not a WAV file, just some text that was renamed.\n"
            .repeat(20)
            .as_slice(),
    );
    let e = decode_file(&text).expect_err("text");
    assert!(matches!(e, AudioError::Unsupported { .. }), "{e:?}");
    assert!(e.to_string().contains("readme.wav"), "{e}");

    let e = decode_file(dir.path()).expect_err("directory");
    assert!(matches!(e, AudioError::Io { .. }), "{e:?}");

    let mut rng = Lcg(99);
    for (k, ext) in ["wav", "flac", "mp3", "ogg", "m4a", "bin"]
        .iter()
        .enumerate()
    {
        for len in [1usize, 3, 4, 12, 44, 100, 4096, 50_000] {
            let bytes: Vec<u8> = (0..len).map(|_| rng.next_usize(256) as u8).collect();
            let p = write(dir.path(), &format!("garbage{k}_{len}.{ext}"), &bytes);
            assert!(decode_file(&p).is_err(), "garbage {} decoded", p.display());
        }
    }
    // Magic numbers followed by garbage.
    for magic in [
        &b"RIFF\x10\0\0\0WAVE"[..],
        b"fLaC",
        b"OggS",
        b"ID3\x03\0\0\0\0\0\0",
        b"\xff\xfb",
    ] {
        let mut bytes = magic.to_vec();
        bytes.extend((0..3000).map(|_| rng.next_usize(256) as u8));
        let p = write(dir.path(), "magic.bin", &bytes);
        assert!(
            decode_file(&p).is_err(),
            "magic {magic:?} + garbage decoded"
        );
    }
}

#[test]
fn wav_header_problems_are_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    let ints: Vec<i32> = (0..16_000).map(|i| (i % 200) - 100).collect();
    let good = wav_int(16, 1, 16_000, &ints);

    // Truncated in the data chunk: fewer bytes than the header declares.
    let p = write(dir.path(), "trunc.wav", &good[..good.len() / 2]);
    let e = decode_file(&p).expect_err("truncated wav");
    assert!(matches!(e, AudioError::Corrupt { .. }), "{e:?}");

    // Truncated in the header.
    for cut in [10, 20, 30, 40] {
        let p = write(dir.path(), "hdr.wav", &good[..cut]);
        assert!(decode_file(&p).is_err(), "header cut at {cut} decoded");
    }

    // Sample rate 0 and 1000 Hz.
    for rate in [0u32, 1000] {
        let p = write(dir.path(), "rate.wav", &wav_int(16, 1, rate, &ints));
        let e = decode_file(&p).expect_err("bad rate");
        assert!(e.to_string().contains("rate.wav"), "{e}");
        if rate == 1000 {
            assert!(
                matches!(e, AudioError::UnsupportedSampleRate { rate: 1000, .. }),
                "{e:?}"
            );
        }
    }

    // No samples at all.
    let p = write(dir.path(), "nodata.wav", &wav_bytes(1, 1, 16_000, 16, &[]));
    let e = decode_file(&p).expect_err("no samples");
    assert!(
        matches!(
            e,
            AudioError::ZeroLength { .. } | AudioError::Corrupt { .. }
        ),
        "{e:?}"
    );

    // NaN and infinity in a float file.
    let mut vals = vec![0.1f32; 100];
    vals[37] = f32::NAN;
    let p = write(dir.path(), "nan.wav", &wav_f32(1, 16_000, &vals));
    let e = decode_file(&p).expect_err("nan");
    assert!(
        matches!(e, AudioError::NonFinite { index: 37, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("nan.wav"), "{e}");
    vals[37] = 0.0;
    vals[50] = f32::INFINITY;
    let p = write(dir.path(), "inf.wav", &wav_f32(1, 16_000, &vals));
    let e = decode_file(&p).expect_err("inf");
    assert!(
        matches!(e, AudioError::NonFinite { index: 50, .. }),
        "{e:?}"
    );
}

#[test]
fn mutated_wavs_never_panic() {
    let ints: Vec<i32> = (0..4000).map(|i| ((i * 7919) % 30000) - 15000).collect();
    let good = wav_int(16, 2, 44_100, &ints);
    let mut rng = Lcg(7);
    for _ in 0..400 {
        let mut b = good.clone();
        for _ in 0..1 + rng.next_usize(6) {
            let i = rng.next_usize(60.min(b.len()));
            b[i] = rng.next_usize(256) as u8;
        }
        let cut = if rng.next_usize(2) == 0 {
            b.len()
        } else {
            rng.next_usize(b.len())
        };
        b.truncate(cut);
        let _ = decode_bytes(b, "<mutated>", Some("wav"));
    }
}

#[test]
fn grid_flac_decodes_and_truncated_or_damaged_copies_fail() {
    let src = grid_flac("bbaf2n");
    let audio = decode_file(&src).expect("decode GRID flac");
    assert_eq!(audio.sample_rate, 44_100);
    assert!(
        (audio.duration_secs() - 3.0).abs() < 0.05,
        "{}",
        audio.duration_secs()
    );
    assert!(audio
        .samples
        .iter()
        .all(|x| x.is_finite() && x.abs() <= 1.0));

    let bytes = std::fs::read(&src).expect("read flac");
    let dir = tempfile::tempdir().expect("tempdir");
    for frac in [0.2, 0.5, 0.9, 0.99] {
        let cut = (bytes.len() as f64 * frac) as usize;
        let p = write(dir.path(), "cut.flac", &bytes[..cut]);
        let e = decode_file(&p).expect_err("truncated flac must fail");
        assert!(matches!(e, AudioError::Corrupt { .. }), "cut {frac}: {e:?}");
        assert!(e.to_string().contains("cut.flac"), "{e}");
    }
    for cut in [4, 8, 42, 100] {
        let p = write(dir.path(), "hdr.flac", &bytes[..cut]);
        assert!(decode_file(&p).is_err(), "header cut at {cut} decoded");
    }
    // Flipped bytes in the audio frames: CRC/MD5 catch them; header damage must not panic.
    let mut rng = Lcg(3);
    for k in 0..60 {
        let mut b = bytes.clone();
        let lo = if k < 40 { bytes.len() / 10 } else { 0 };
        let i = lo + rng.next_usize(bytes.len() - lo);
        b[i] ^= 1 + rng.next_usize(255) as u8;
        let r = decode_bytes(b, "<damaged>", Some("flac"));
        if k < 40 {
            assert!(
                r.is_err(),
                "damaged audio frame at byte {i} decoded without error"
            );
        }
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_decodes_as_the_file_it_carries() {
    // `mouthsync cues <(ffmpeg … -f wav -)` hands over a pipe: no length, no seeking.
    let dir = tempfile::tempdir().expect("tempdir");
    let ints = ramp_values(16, 4001);
    let bytes = wav_int(16, 1, 16_000, &ints);
    let file = write(dir.path(), "plain.wav", &bytes);
    let fifo = dir.path().join("pipe.wav");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::write(&fifo, &bytes).expect("write the fifo"))
    };
    let piped = decode_file(&fifo).expect("the fifo decodes");
    writer.join().unwrap();
    let plain = decode_file(&file).unwrap();
    assert_eq!(piped.sample_rate, plain.sample_rate);
    assert_eq!(piped.samples, plain.samples);
    // A FIFO whose writer sends nothing is an empty file, said as such.
    let silent = dir.path().join("silent.wav");
    let made = std::process::Command::new("mkfifo").arg(&silent).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let writer = {
        let silent = silent.clone();
        std::thread::spawn(move || drop(std::fs::File::create(&silent)))
    };
    let e = decode_file(&silent).expect_err("nothing was sent");
    writer.join().unwrap();
    assert!(matches!(e, AudioError::EmptyFile { .. }), "{e:?}");
}

/// An MP3 as ffmpeg writes it (an Info frame first, every frame the same size at 48 kHz) is
/// whole and says nothing; cut inside a frame it warns; cut where a frame ends it is whole.
#[test]
fn mp3_frames_are_walked_to_tell_a_cut_file_from_a_whole_one() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/tone48k.mp3");
    let whole = decode_file(&path).unwrap();
    assert!(whole.warnings.is_empty(), "{:?}", whole.warnings);
    let bytes = std::fs::read(&path).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let cut = dir.path().join("cut.mp3");
    // 64 kb/s at 48 kHz: 192-byte frames after the ID3v2 tag; 100 bytes short of the end is
    // inside the last one, 192 short is where the one before it ends.
    std::fs::write(&cut, &bytes[..bytes.len() - 100]).unwrap();
    let a = decode_file(&cut).unwrap();
    assert!(
        a.warnings.iter().any(|w| w.contains("truncated")),
        "{:?}",
        a.warnings
    );
    std::fs::write(&cut, &bytes[..bytes.len() - 192]).unwrap();
    let a = decode_file(&cut).unwrap();
    assert!(a.warnings.is_empty(), "{:?}", a.warnings);
}
