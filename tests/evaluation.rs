//! The evaluation command runs every evaluation: `tools/evaluate.sh` lists exactly the test files
//! whose size `MOUTHSYNC_EVAL` chooses (those calling `common::Size::from_env`), so none is left
//! at its default-suite slice when the whole evaluation is asked for.

use std::path::Path;

#[test]
fn the_evaluation_command_lists_every_evaluation() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let script = std::fs::read_to_string(root.join("tools/evaluate.sh")).unwrap();
    let line = script
        .lines()
        .find_map(|l| l.strip_prefix("EVALUATIONS=("))
        .expect("tools/evaluate.sh has an EVALUATIONS=(…) line");
    let mut listed: Vec<&str> = line.trim_end_matches(')').split_whitespace().collect();
    listed.sort_unstable();
    let mut sized = Vec::new();
    for e in std::fs::read_dir(root.join("tests")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "rs")
            && std::fs::read_to_string(&p)
                .unwrap()
                .contains(concat!("Size::", "from_env()"))
        {
            sized.push(p.file_stem().unwrap().to_str().unwrap().to_string());
        }
    }
    sized.sort_unstable();
    assert!(sized.len() >= 5, "{sized:?}");
    assert_eq!(listed, sized, "tools/evaluate.sh's EVALUATIONS");
}
