//! The articulator layer of the AVAM (paper Table I): six discrete articulator variables, their
//! joint *configurations*, and the phone-state → canonical configuration mapping of
//! `articulators.tsv`.
//!
//! Value indices follow Table I's order:
//!
//! | # | articulator | values (index 0, 1, …) | visible | ordinal |
//! |---|---|---|---|---|
//! | 0 | voicing | on, off | no | no |
//! | 1 | velum | open, closed | no | no |
//! | 2 | manner | closure, sonorant, fricative, burst | no | no |
//! | 3 | lipRounding | rounded, slight, mid, wide | yes | yes |
//! | 4 | tongueShow | teeth, ridge, alveolar, other | yes | no |
//! | 5 | teethShow | on, off | yes | no |
//!
//! A configuration is the value of all six; it is encoded as a mixed-radix index
//! `0..N_CONFIGS` (voicing most significant). The visible part (lipRounding, tongueShow,
//! teethShow) has its own index `0..N_VISIBLE_CONFIGS`.

use crate::data::{N_PHONES, PHONES, STATES_PER_PHONE};
use crate::error::{ModelError, Result};
use serde::{Deserialize, Serialize};

/// Number of articulator variables.
pub const N_ARTICULATORS: usize = 6;
/// Number of values of each articulator.
pub const CARDINALITIES: [usize; N_ARTICULATORS] = [2, 2, 4, 4, 4, 2];
/// Largest cardinality.
pub const MAX_CARDINALITY: usize = 4;
/// Names of the articulators (Table I).
pub const ARTICULATOR_NAMES: [&str; N_ARTICULATORS] = [
    "voicing",
    "velum",
    "manner",
    "lipRounding",
    "tongueShow",
    "teethShow",
];
/// Names of the values, as written in `articulators.tsv`.
pub const VALUE_NAMES: [&[&str]; N_ARTICULATORS] = [
    &["on", "off"],
    &["open", "closed"],
    &["closure", "sonorant", "fricative", "burst"],
    &["rounded", "slight", "mid", "wide"],
    &["teeth", "ridge", "alveolar", "other"],
    &["on", "off"],
];
/// One of the six articulators of Table I; its discriminant is its index in every
/// per-articulator array ([`ARTICULATOR_NAMES`], [`CARDINALITIES`], [`Config`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Articulator {
    Voicing,
    Velum,
    Manner,
    LipRounding,
    TongueShow,
    TeethShow,
}

impl Articulator {
    /// All six, in Table I order.
    pub const ALL: [Articulator; N_ARTICULATORS] = [
        Articulator::Voicing,
        Articulator::Velum,
        Articulator::Manner,
        Articulator::LipRounding,
        Articulator::TongueShow,
        Articulator::TeethShow,
    ];

    /// Its index in the per-articulator arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Its name as tracks and `articulators.tsv` write it (`lipRounding`).
    pub fn name(self) -> &'static str {
        ARTICULATOR_NAMES[self.index()]
    }

    /// Its values' names, in value order.
    pub fn value_names(self) -> &'static [&'static str] {
        VALUE_NAMES[self.index()]
    }

    /// The articulator of a name ([`Articulator::name`]).
    ///
    /// ```
    /// use mouthsync_models::avam::articulators::Articulator;
    /// assert_eq!(Articulator::from_name("lipRounding"), Some(Articulator::LipRounding));
    /// assert_eq!(Articulator::from_name("jaw"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Articulator> {
        Articulator::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// A value of one articulator: the value enums below, each tied to its articulator.
pub trait ArticulatorValue: Copy {
    /// The articulator this is a value of.
    const ARTICULATOR: Articulator;
    /// Its index among the articulator's values.
    fn index(self) -> usize;
    /// Its name ([`VALUE_NAMES`]).
    fn name(self) -> &'static str {
        Self::ARTICULATOR.value_names()[self.index()]
    }
}

macro_rules! articulator_values {
    ($($(#[$doc:meta])* $ty:ident of $art:ident { $($v:ident),+ })+) => {$(
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $ty { $($v),+ }
        impl ArticulatorValue for $ty {
            const ARTICULATOR: Articulator = Articulator::$art;
            fn index(self) -> usize {
                self as usize
            }
        }
    )+};
}

articulator_values! {
    /// Values of [`Articulator::Voicing`].
    Voicing of Voicing { On, Off }
    /// Values of [`Articulator::Velum`].
    Velum of Velum { Open, Closed }
    /// Values of [`Articulator::Manner`].
    Manner of Manner { Closure, Sonorant, Fricative, Burst }
    /// Values of [`Articulator::LipRounding`] (ordinal: from rounded to wide).
    LipRounding of LipRounding { Rounded, Slight, Mid, Wide }
    /// Values of [`Articulator::TongueShow`].
    TongueShow of TongueShow { Teeth, Ridge, Alveolar, Other }
    /// Values of [`Articulator::TeethShow`].
    TeethShow of TeethShow { On, Off }
}

/// Ordinal articulators: their value can only move to an adjacent value from one frame to the
/// next (lips cannot go from rounded to wide without passing through slight and mid).
pub const ORDINAL: [bool; N_ARTICULATORS] = [false, false, false, true, false, false];
/// The visible articulators (parents of the visual stream).
pub const VISIBLE: [usize; 3] = [3, 4, 5];
/// Number of joint configurations.
pub const N_CONFIGS: usize = 2 * 2 * 4 * 4 * 4 * 2;
/// Number of visible configurations.
pub const N_VISIBLE_CONFIGS: usize = 4 * 4 * 2;
/// Number of sub-phone state values `q` (41 phones × 3 states).
pub const N_Q: usize = N_PHONES * STATES_PER_PHONE;

/// `q` index of (phone, state).
#[inline]
pub fn q_index(phone: usize, state: usize) -> usize {
    phone * STATES_PER_PHONE + state
}

/// Human-readable name of `q`, e.g. `AA[1]`.
pub fn q_name(q: usize) -> String {
    let p = q / STATES_PER_PHONE;
    match PHONES.get(p) {
        Some(name) => format!("{name}[{}]", q % STATES_PER_PHONE),
        None => format!("q{q}"),
    }
}

/// One value per articulator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Config(pub [u8; N_ARTICULATORS]);

impl Config {
    /// Mixed-radix index in `0..N_CONFIGS`.
    pub fn index(&self) -> usize {
        let mut i = 0;
        for (a, &v) in self.0.iter().enumerate() {
            i = i * CARDINALITIES[a] + v as usize;
        }
        i
    }

    /// Inverse of [`Config::index`]; `None` if out of range.
    pub fn from_index(mut i: usize) -> Option<Config> {
        if i >= N_CONFIGS {
            return None;
        }
        let mut v = [0u8; N_ARTICULATORS];
        for a in (0..N_ARTICULATORS).rev() {
            v[a] = (i % CARDINALITIES[a]) as u8;
            i /= CARDINALITIES[a];
        }
        Some(Config(v))
    }

    /// True if every value is within its articulator's range.
    pub fn is_valid(&self) -> bool {
        self.0
            .iter()
            .zip(CARDINALITIES)
            .all(|(&v, c)| (v as usize) < c)
    }

    /// Index of the visible part (lipRounding, tongueShow, teethShow) in `0..N_VISIBLE_CONFIGS`.
    pub fn visible_index(&self) -> usize {
        (self.0[3] as usize * 4 + self.0[4] as usize) * 2 + self.0[5] as usize
    }

    /// Value of articulator `a`.
    #[inline]
    pub fn get(&self, a: usize) -> usize {
        self.0[a] as usize
    }

    /// True if this configuration has value `v` (of `v`'s articulator).
    #[inline]
    pub fn is<V: ArticulatorValue>(&self, v: V) -> bool {
        self.get(V::ARTICULATOR.index()) == v.index()
    }

    /// `voicing=on velum=closed …`.
    pub fn describe(&self) -> String {
        (0..N_ARTICULATORS)
            .map(|a| {
                let v = VALUE_NAMES[a].get(self.get(a)).copied().unwrap_or("?");
                format!("{}={v}", ARTICULATOR_NAMES[a])
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The visible values `[lipRounding, tongueShow, teethShow]` of a visible index.
pub fn visible_values(v: usize) -> [usize; 3] {
    [v / 8 % 4, v / 2 % 4, v % 2]
}

/// True if articulator `a` may go from `prev` to `next` in one frame.
#[inline]
pub fn transition_allowed(a: usize, prev: usize, next: usize) -> bool {
    !ORDINAL[a] || prev.abs_diff(next) <= 1
}

/// One step of articulator `a` from `from` towards `to`: `to` itself for a nominal articulator,
/// the adjacent value in the direction of `to` for an ordinal one.
#[inline]
pub fn step_towards(a: usize, from: usize, to: usize) -> usize {
    if ORDINAL[a] && from.abs_diff(to) > 1 {
        if to > from {
            from + 1
        } else {
            from - 1
        }
    } else {
        to
    }
}

/// Distance between two values of articulator `a` (|Δ| for ordinal, 0/1 otherwise).
#[inline]
pub fn value_distance(a: usize, x: usize, y: usize) -> f64 {
    if ORDINAL[a] {
        x.abs_diff(y) as f64
    } else if x == y {
        0.0
    } else {
        1.0
    }
}

/// The phone-state → canonical articulator configuration table (`articulators.tsv`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArticulatorMap {
    canonical: Vec<Config>,
    reasons: Vec<String>,
}

/// The mapping shipped with the crate.
pub const BUILTIN_MAPPING: &str = include_str!("../../articulators.tsv");

impl ArticulatorMap {
    /// The mapping of `articulators.tsv` compiled into the crate.
    pub fn builtin() -> Result<Self> {
        Self::parse(BUILTIN_MAPPING)
    }

    /// Parses the tab/space separated mapping format (see the head of `articulators.tsv`).
    /// Every (phone, state) must be covered exactly once.
    pub fn parse(text: &str) -> Result<Self> {
        let mut canonical: Vec<Option<Config>> = vec![None; N_Q];
        let mut reasons = vec![String::new(); N_Q];
        for (ln, raw) in text.lines().enumerate() {
            let (body, reason) = match raw.find('#') {
                Some(i) => (&raw[..i], raw[i + 1..].trim()),
                None => (raw, ""),
            };
            let f: Vec<&str> = body.split_whitespace().collect();
            if f.is_empty() {
                continue;
            }
            let bad = |msg: String| {
                ModelError::Invalid(format!("articulator map line {}: {msg}", ln + 1))
            };
            if f.len() != 2 + N_ARTICULATORS {
                return Err(bad(format!(
                    "expected `phone states {}`, got {} fields",
                    ARTICULATOR_NAMES.join(" "),
                    f.len()
                )));
            }
            let phone = PHONES
                .iter()
                .position(|&p| p == f[0])
                .ok_or_else(|| bad(format!("unknown phone `{}`", f[0])))?;
            let states: Vec<usize> = if f[1] == "*" {
                (0..STATES_PER_PHONE).collect()
            } else {
                f[1].split(',')
                    .map(|s| match s.trim().parse::<usize>() {
                        Ok(v) if v < STATES_PER_PHONE => Ok(v),
                        _ => Err(bad(format!("bad state list `{}`", f[1]))),
                    })
                    .collect::<Result<_>>()?
            };
            let mut values = [0u8; N_ARTICULATORS];
            for a in 0..N_ARTICULATORS {
                let v = VALUE_NAMES[a]
                    .iter()
                    .position(|&n| n == f[2 + a])
                    .ok_or_else(|| {
                        bad(format!(
                            "`{}` is not a value of {} ({})",
                            f[2 + a],
                            ARTICULATOR_NAMES[a],
                            VALUE_NAMES[a].join("|")
                        ))
                    })?;
                values[a] = v as u8;
            }
            for s in states {
                let q = q_index(phone, s);
                if canonical[q].is_some() {
                    return Err(bad(format!("{} state {s} mapped twice", PHONES[phone])));
                }
                canonical[q] = Some(Config(values));
                reasons[q] = reason.to_string();
            }
        }
        let mut out = Vec::with_capacity(N_Q);
        for (q, c) in canonical.into_iter().enumerate() {
            match c {
                Some(c) => out.push(c),
                None => {
                    return Err(ModelError::Invalid(format!(
                        "articulator map: no entry for {}",
                        q_name(q)
                    )))
                }
            }
        }
        Ok(Self {
            canonical: out,
            reasons,
        })
    }

    /// Canonical configuration of sub-phone state `q` (`q < N_Q`, else the `sil` mapping).
    #[inline]
    pub fn canonical(&self, q: usize) -> Config {
        self.canonical
            .get(q)
            .or(self.canonical.last())
            .copied()
            .unwrap_or(Config([0; N_ARTICULATORS]))
    }

    /// All canonical configurations, by `q`.
    pub fn canonical_all(&self) -> &[Config] {
        &self.canonical
    }

    /// The phonetic reason given for `q`'s mapping.
    pub fn reason(&self, q: usize) -> &str {
        self.reasons.get(q).map(String::as_str).unwrap_or("")
    }

    pub(crate) fn validate(&self) -> Result<()> {
        if self.canonical.len() != N_Q || self.reasons.len() != N_Q {
            return Err(ModelError::Invalid(format!(
                "articulator map has {} entries, expected {N_Q}",
                self.canonical.len()
            )));
        }
        if let Some(q) = self.canonical.iter().position(|c| !c.is_valid()) {
            return Err(ModelError::Invalid(format!(
                "articulator map: invalid configuration for {}",
                q_name(q)
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod typed_tests {
    use super::*;

    #[test]
    fn the_typed_articulators_and_values_are_table_i() {
        assert_eq!(Articulator::ALL.map(Articulator::name), ARTICULATOR_NAMES);
        for a in Articulator::ALL {
            assert_eq!(a.value_names().len(), CARDINALITIES[a.index()]);
            assert_eq!(Articulator::from_name(a.name()), Some(a));
        }
        // Each enum's last value closes its articulator's range and is named as the table.
        let last = [
            (
                Voicing::Off.index(),
                Voicing::Off.name(),
                Voicing::ARTICULATOR,
            ),
            (
                Velum::Closed.index(),
                Velum::Closed.name(),
                Velum::ARTICULATOR,
            ),
            (
                Manner::Burst.index(),
                Manner::Burst.name(),
                Manner::ARTICULATOR,
            ),
            (
                LipRounding::Wide.index(),
                LipRounding::Wide.name(),
                LipRounding::ARTICULATOR,
            ),
            (
                TongueShow::Other.index(),
                TongueShow::Other.name(),
                TongueShow::ARTICULATOR,
            ),
            (
                TeethShow::Off.index(),
                TeethShow::Off.name(),
                TeethShow::ARTICULATOR,
            ),
        ];
        for (a, (i, name, art)) in Articulator::ALL.into_iter().zip(last) {
            assert_eq!(art, a);
            assert_eq!(i + 1, CARDINALITIES[a.index()]);
            assert_eq!(name, *VALUE_NAMES[a.index()].last().unwrap());
        }
        assert_eq!(Manner::Fricative.name(), "fricative");
        assert_eq!(LipRounding::Slight.index(), 1);
        assert_eq!(TongueShow::Alveolar.name(), "alveolar");
        let c = Config([0, 1, 0, 3, 2, 1]);
        assert!(c.is(Voicing::On) && c.is(Velum::Closed) && c.is(Manner::Closure));
        assert!(c.is(LipRounding::Wide) && c.is(TongueShow::Alveolar) && c.is(TeethShow::Off));
        assert!(!c.is(TeethShow::On) && !c.is(LipRounding::Mid));
    }
}
