//! Phone set, pronouncing dictionary (CMUdict, stress stripped) and the GRID grammar.

use crate::error::{AvsrError, Result};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;

/// The phones (39 ARPAbet + `sil` + `sp`), in the order of the project's phone table
/// (`mouthsync_models::data::PHONES`); ids index this table.
pub const PHONES: [&str; 41] = [
    "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH",
    "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "T", "TH", "UH",
    "UW", "V", "W", "Y", "Z", "ZH", "sil", "sp",
];
/// Number of phones.
pub const N_PHONES: usize = PHONES.len();
/// Id of `sil`.
pub const SIL: usize = 39;
/// Id of `sp`.
pub const SP: usize = 40;
/// Emitting states per phone model.
pub const STATES_PER_PHONE: usize = 3;
/// MFCC_0_D_A dimension.
pub const AUDIO_DIM: usize = 39;
/// Eigenlip parameters per frame (30 per RGB channel).
pub const VISUAL_DIM: usize = 90;

/// Phone id of an ARPAbet name (stress digits ignored) or `sil` / `sp`.
pub fn phone_id(name: &str) -> Result<usize> {
    let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
    PHONES
        .iter()
        .position(|p| p.eq_ignore_ascii_case(base))
        .ok_or_else(|| AvsrError::UnknownPhone(name.to_string()))
}

/// Name of a phone id.
pub fn phone_name(id: usize) -> &'static str {
    PHONES.get(id).copied().unwrap_or("?")
}

/// The six word slots of a GRID sentence, in order:
/// command, colour, preposition, letter (no `w`), digit, adverb.
pub const GRID_SLOTS: [&[&str]; 6] = [
    &["bin", "lay", "place", "set"],
    &["blue", "green", "red", "white"],
    &["at", "by", "in", "with"],
    &[
        "a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "m", "n", "o", "p", "q", "r",
        "s", "t", "u", "v", "x", "y", "z",
    ],
    &[
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine",
    ],
    &["again", "now", "please", "soon"],
];

/// Word → pronunciations (phone-id sequences). Deterministic order (`BTreeMap`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Lexicon {
    entries: BTreeMap<String, Vec<Vec<usize>>>,
}

impl Lexicon {
    /// Reads a dictionary in CMUdict's format (`word[(n)] PH1 PH2 ...`, `;;;` comments).
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| AvsrError::io(path, e))?;
        Self::parse(&text, path)
    }

    /// Parses CMUdict text; `origin` names it in errors. Lines with phones outside the
    /// project's phone set are errors; duplicate pronunciations (after stress stripping) are
    /// merged.
    pub fn parse(text: &str, origin: &Path) -> Result<Self> {
        let mut entries: BTreeMap<String, Vec<Vec<usize>>> = BTreeMap::new();
        for (i, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() || line.starts_with(";;;") {
                continue;
            }
            let mut parts = line.split_whitespace();
            let Some(head) = parts.next() else { continue };
            let word = match head.find('(') {
                Some(p) if head.ends_with(')') => &head[..p],
                _ => head,
            };
            let pron = parts
                .map(phone_id)
                .collect::<Result<Vec<_>>>()
                .map_err(|e| AvsrError::parse(origin, i + 1, e.to_string()))?;
            if pron.is_empty() {
                return Err(AvsrError::parse(
                    origin,
                    i + 1,
                    format!("word `{word}` has no phones"),
                ));
            }
            let prons = entries.entry(word.to_lowercase()).or_default();
            if !prons.contains(&pron) {
                prons.push(pron);
            }
        }
        if entries.is_empty() {
            return Err(AvsrError::parse(origin, 0, "the dictionary has no entries"));
        }
        Ok(Self { entries })
    }

    /// A lexicon from explicit entries (tests, synthetic grammars).
    pub fn from_entries<I, S>(entries: I) -> Result<Self>
    where
        I: IntoIterator<Item = (S, Vec<Vec<usize>>)>,
        S: Into<String>,
    {
        let mut map = BTreeMap::new();
        for (w, prons) in entries {
            let w: String = w.into();
            if prons.is_empty() || prons.iter().any(|p| p.is_empty()) {
                return Err(AvsrError::InvalidParameter(format!(
                    "word `{w}` needs non-empty pronunciations"
                )));
            }
            if let Some(&p) = prons.iter().flatten().find(|&&p| p >= N_PHONES) {
                return Err(AvsrError::InvalidParameter(format!(
                    "word `{w}`: phone id {p} out of range"
                )));
            }
            map.insert(w.to_lowercase(), prons);
        }
        Ok(Self { entries: map })
    }

    /// Pronunciations of `word` (case-insensitive).
    pub fn pronunciations(&self, word: &str) -> Result<&[Vec<usize>]> {
        self.entries
            .get(&word.to_lowercase())
            .map(|v| v.as_slice())
            .ok_or_else(|| AvsrError::UnknownWord(word.to_string()))
    }

    /// Number of words.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True without words.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Only the given words (all must be present).
    pub fn restrict<'a>(&self, words: impl IntoIterator<Item = &'a str>) -> Result<Self> {
        let mut map = BTreeMap::new();
        for w in words {
            map.insert(w.to_lowercase(), self.pronunciations(w)?.to_vec());
        }
        Ok(Self { entries: map })
    }

    /// Keeps, for every word, only the pronunciations seen in `observations` (word sequences
    /// with the phone sequence they were aligned to, `sil` / `sp` removed); words never
    /// observed keep all their pronunciations. This picks e.g. GRID's `a` = `EY` from the
    /// forced-alignment labels. Returns the lexicon and the number of observations whose phones
    /// could be segmented into the words' pronunciations.
    pub fn select_observed(&self, observations: &[(Vec<String>, Vec<usize>)]) -> (Self, usize) {
        let mut seen: HashMap<(String, usize), usize> = HashMap::new();
        let mut matched = 0;
        for (words, phones) in observations {
            let Ok(prons) = words
                .iter()
                .map(|w| self.pronunciations(w))
                .collect::<Result<Vec<_>>>()
            else {
                continue;
            };
            let mut choice = Vec::with_capacity(words.len());
            if segment(&prons, phones, 0, 0, &mut choice) {
                matched += 1;
                for (w, &c) in words.iter().zip(&choice) {
                    *seen.entry((w.to_lowercase(), c)).or_default() += 1;
                }
            }
        }
        let mut out = BTreeMap::new();
        for (w, prons) in &self.entries {
            let kept: Vec<Vec<usize>> = prons
                .iter()
                .enumerate()
                .filter(|(i, _)| seen.contains_key(&(w.clone(), *i)))
                .map(|(_, p)| p.clone())
                .collect();
            out.insert(
                w.clone(),
                if kept.is_empty() { prons.clone() } else { kept },
            );
        }
        (Self { entries: out }, matched)
    }
}

/// Depth-first segmentation of `phones[pos..]` into the remaining words' pronunciations.
fn segment(
    prons: &[&[Vec<usize>]],
    phones: &[usize],
    k: usize,
    pos: usize,
    choice: &mut Vec<usize>,
) -> bool {
    if k == prons.len() {
        return pos == phones.len();
    }
    for (ai, alt) in prons[k].iter().enumerate() {
        if phones.len() >= pos + alt.len() && phones[pos..pos + alt.len()] == alt[..] {
            choice.push(ai);
            if segment(prons, phones, k + 1, pos + alt.len(), choice) {
                return true;
            }
            choice.pop();
        }
    }
    false
}

/// All words of the GRID grammar.
pub fn grid_words() -> impl Iterator<Item = &'static str> {
    GRID_SLOTS.iter().flat_map(|s| s.iter().copied())
}
