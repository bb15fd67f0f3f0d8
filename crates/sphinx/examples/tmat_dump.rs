fn main() {
    let m = mouthsync_sphinx::bundled().unwrap();
    for t in m.tmat.log.iter().take(3) {
        for row in t { println!("{:?}", row.map(|l| (l.exp() * 1000.0).round() / 1000.0)); }
        println!();
    }
}
