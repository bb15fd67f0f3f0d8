use std::io::BufReader;
fn main() {
    let p = std::env::args().nth(1).unwrap();
    let f = std::fs::File::open(&p).unwrap();
    let size = f.metadata().unwrap().len();
    let mut r = mp4::Mp4Reader::read_header(BufReader::new(f), size).unwrap();
    let (&id, t) = r.tracks().iter().next().unwrap();
    let n = t.sample_count();
    let avcc = &t.trak.mdia.minf.stbl.stsd.avc1.as_ref().unwrap().avcc;
    println!(
        "profile {} level {} sps {} pps {} stss {:?}",
        avcc.avc_profile_indication,
        avcc.avc_level_indication,
        avcc.sequence_parameter_sets.len(),
        avcc.picture_parameter_sets.len(),
        t.trak
            .mdia
            .minf
            .stbl
            .stss
            .as_ref()
            .map(|s| s.entries.clone())
    );
    for i in 1..=n.min(16) {
        let s = r.read_sample(id, i).unwrap().unwrap();
        let b = &s.bytes[..];
        let mut k = 0;
        let mut types = vec![];
        while k + 4 <= b.len() {
            let l = u32::from_be_bytes([b[k], b[k + 1], b[k + 2], b[k + 3]]) as usize;
            types.push(b[k + 4] & 0x1f);
            k += 4 + l;
        }
        println!(
            "sample {i} sync {} off {} types {:?}",
            s.is_sync, s.rendering_offset, types
        );
    }
}
