use mouthsync_render::*;
use std::path::Path;
fn main() {
    let v = mouthsync_video::decode_mp4(Path::new("/work/shared/corpus/grid-s1/video/lgaz8p.mp4")).unwrap();
    let a = mouthsync_audio::decode_file(Path::new("/work/shared/corpus/grid-s1/audio/lgaz8p.flac")).unwrap();
    let mut w = VideoWriter::create(Path::new("/tmp/web/noaudio.mp4"), 360, 288, &VideoConfig::default(), None).unwrap();
    for f in &v.frames { w.push(f).unwrap(); }
    w.finish().unwrap();
    let mut w = VideoWriter::create(Path::new("/tmp/web/withaudio.mp4"), 360, 288, &VideoConfig::default(), Some(Soundtrack { samples: &a.samples, sample_rate: a.sample_rate })).unwrap();
    for f in &v.frames { w.push(f).unwrap(); }
    w.finish().unwrap();
}
