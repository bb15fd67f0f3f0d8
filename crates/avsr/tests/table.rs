//! The choice of the visual stream exponent. (`run_table` end to end on real data is
//! `tests/avsr_store.rs` of the main crate, which prepares the store it needs.)

use mouthsync_avsr::experiment::choose_delta;
use mouthsync_avsr::score::ScoreCounts;

#[test]
fn delta_choice_takes_the_middle_of_ties() {
    let c = |errors: usize| ScoreCounts {
        n: 100,
        hits: 100 - errors,
        subs: errors,
        sentences: 10,
        ..Default::default()
    };
    let curve = vec![
        (0.0, c(5)),
        (0.1, c(3)),
        (0.2, c(3)),
        (0.3, c(3)),
        (0.4, c(6)),
    ];
    assert_eq!(choose_delta(&curve), Some((0.2, 3.0)));
    let curve = vec![(0.0, c(3)), (0.1, c(3)), (0.2, c(4))];
    assert_eq!(choose_delta(&curve), Some((0.0, 3.0)));
    assert_eq!(choose_delta(&[]), None);
}
