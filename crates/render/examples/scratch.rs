use std::path::Path;
fn main() {
    let id = std::env::args().nth(1).unwrap_or("bbaf2n".into());
    let v = mouthsync_video::decode_mp4(Path::new(&format!("/work/shared/corpus/grid-s1/video/{id}.mp4"))).unwrap();
    let t = mouthsync_video::MouthTracker::default().track(&v.frames).unwrap();
    println!("n={} scale={} eye_d={} face_w={}", v.frames.len(), t.scale, t.eye_distance, t.face_width);
    for (i, l) in t.layouts.iter().enumerate().step_by(10) {
        println!("{i} {:?}", l);
    }
    for k in [0usize, 30, 40] {
        let o = mouthsync_video::draw_overlay(&v.frames[k], &t.boxes[k], 64, 40, Some(&t.layouts[k]));
        o.save(format!("/tmp/scratch_{id}_{k}.png")).unwrap();
    }
    let s = mouthsync_video::contact_sheet(&t.crops, 3, 5);
    s.save(format!("/tmp/scratch_{id}_sheet.png")).unwrap();
}
