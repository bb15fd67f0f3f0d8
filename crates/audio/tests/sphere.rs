//! NIST SPHERE input: TIMIT's own format, recognised by its magic whatever the file's name, in
//! both byte orders, through every entry point (`decode_file`, `load_16k`, `decode_bytes`).
//! The real file is read from the shared corpus beside the repository.

mod common;

use common::shared_dir;
use mouthsync_audio::sphere::{parse_header, sphere16, ByteOrder};
use mouthsync_audio::{decode_bytes, decode_file, load_16k, AudioError};

#[test]
fn timit_sphere_file_named_wav_is_read_to_its_declared_length() {
    let path = shared_dir().join("corpus/timit-dev/dr1-fvmh0/si836.wav");
    let bytes = std::fs::read(&path).expect("read si836.wav");
    let header = parse_header(&bytes, &path).expect("header");
    assert_eq!(header.sample_count, Some(68_813));
    assert_eq!((header.sample_rate, header.channels), (16_000, 1));
    let audio = decode_file(&path).expect("decode");
    assert_eq!(audio.sample_rate, 16_000);
    assert_eq!(audio.samples.len() as u64, header.sample_count.unwrap());
    // The header's sample_min / sample_max are the data's.
    let text = String::from_utf8_lossy(&bytes[..1024]).to_string();
    let field = |k: &str| -> f32 {
        let line = text.lines().find(|l| l.starts_with(k)).unwrap();
        line.rsplit(' ').next().unwrap().parse().unwrap()
    };
    let lo = audio.samples.iter().copied().fold(f32::MAX, f32::min) * 32_768.0;
    let hi = audio.samples.iter().copied().fold(f32::MIN, f32::max) * 32_768.0;
    assert_eq!((lo, hi), (field("sample_min"), field("sample_max")));
    // At 16 kHz already: load_16k gives the same samples.
    let a16 = load_16k(&path).expect("load_16k");
    assert_eq!(a16.samples.len(), audio.samples.len());
    assert!(a16
        .samples
        .iter()
        .zip(&audio.samples)
        .all(|(a, b)| (a - b).abs() < 1e-4));
}

#[test]
fn generated_sphere_of_either_byte_order_decodes_and_resamples() {
    let known: Vec<i16> = (0..8_000)
        .map(|i| ((i as f32 * 0.07).sin() * 12_000.0) as i16)
        .collect();
    let dir = tempfile::tempdir().unwrap();
    for order in [ByteOrder::Little, ByteOrder::Big] {
        let bytes = sphere16(&known, 8_000, 1, order);
        let p = dir.path().join(format!("{order:?}.wav"));
        std::fs::write(&p, &bytes).unwrap();
        let a = decode_file(&p).unwrap();
        assert_eq!(a.sample_rate, 8_000);
        let want: Vec<f32> = known.iter().map(|&s| f32::from(s) / 32_768.0).collect();
        assert_eq!(a.samples, want, "{order:?}");
        let b = decode_bytes(bytes, "<stdin>", None).unwrap();
        assert_eq!(b.samples, want);
        // Resampled to 16 kHz as it is decoded.
        let a16 = load_16k(&p).unwrap();
        assert_eq!((a16.sample_rate, a16.samples.len()), (16_000, 16_000));
        // Cut short of its declared count: corrupt, as a truncated WAV.
        let cut = std::fs::read(&p).unwrap();
        std::fs::write(&p, &cut[..cut.len() - 100]).unwrap();
        let e = decode_file(&p).unwrap_err();
        assert!(
            matches!(e, AudioError::Corrupt { .. }) && e.to_string().contains("truncated"),
            "{e}"
        );
        assert_eq!(e.path(), Some(p.as_path()));
    }
    // Shorten-compressed TIMIT (as the LDC ships some) is refused by name.
    let mut b = sphere16(&known, 16_000, 1, ByteOrder::Little);
    let head = String::from_utf8_lossy(&b[..1024]).replacen(
        "sample_coding -s3 pcm",
        "sample_coding -s26 pcm,embedded-shorten-v2.00",
        1,
    );
    b[..1024].copy_from_slice(&head.as_bytes()[..1024]);
    let e = decode_bytes(b, "x.sph", None).unwrap_err();
    assert!(
        matches!(e, AudioError::Unsupported { .. }) && e.to_string().contains("shorten"),
        "{e}"
    );
}
