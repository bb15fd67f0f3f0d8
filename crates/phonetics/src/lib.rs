//! The phone set and the pronouncing dictionary, shared by every mouthsync crate (one table,
//! one CMUdict reader): the 39 ARPAbet phones of CMUdict plus `sil` (silence) and `sp` (short
//! pause), and CMUdict with stress stripped and alternative pronunciations kept (the forced
//! aligner picks among them, as HVite does).

#![forbid(unsafe_code)]

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// Errors of the phone table and the dictionary.
#[derive(Debug, thiserror::Error)]
pub enum PhoneticsError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: line {line}: {msg}")]
    Parse {
        path: PathBuf,
        line: usize,
        msg: String,
    },
    #[error("word `{0}` is not in the lexicon")]
    UnknownWord(String),
    #[error("unknown phone `{0}`")]
    UnknownPhone(String),
    #[error("{0}")]
    Invalid(String),
}

pub type Result<T, E = PhoneticsError> = std::result::Result<T, E>;

fn parse_error(origin: &Path, line: usize, msg: impl Into<String>) -> PhoneticsError {
    PhoneticsError::Parse {
        path: origin.to_path_buf(),
        line,
        msg: msg.into(),
    }
}

/// The 39 ARPAbet phones, in CMUdict's order, then the two non-speech units; ids index this
/// table.
pub const PHONES: [&str; 41] = [
    "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH",
    "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "T", "TH", "UH",
    "UW", "V", "W", "Y", "Z", "ZH", "sil", "sp",
];

/// Number of phones (41).
pub const N_PHONES: usize = PHONES.len();

/// A phone's index into [`PHONES`].
pub type PhoneId = usize;

/// Id of `sil`.
pub const SIL: PhoneId = table_id("sil");
/// Id of `sp`.
pub const SP: PhoneId = table_id("sp");
/// Id of `HH` (the one consonant whose mouth is the following vowel's).
pub const HH: PhoneId = table_id("HH");

/// The id of a name spelt exactly as in [`PHONES`], found when the crate is compiled (a name not
/// in the table fails the build).
const fn table_id(name: &str) -> PhoneId {
    let want = name.as_bytes();
    let mut i = 0;
    while i < PHONES.len() {
        let have = PHONES[i].as_bytes();
        if have.len() == want.len() {
            let mut k = 0;
            while k < have.len() && have[k] == want[k] {
                k += 1;
            }
            if k == have.len() {
                return i;
            }
        }
        i += 1;
    }
    panic!("not in the phone table")
}

/// Looks a phone up by name; CMUdict stress digits (`AH0`) are stripped, case is ignored.
pub fn phone_id(name: &str) -> Result<PhoneId> {
    let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
    PHONES
        .iter()
        .position(|p| p.eq_ignore_ascii_case(base))
        .ok_or_else(|| PhoneticsError::UnknownPhone(name.to_string()))
}

/// The phone's name (`?` for an id outside the table).
pub fn phone_name(id: PhoneId) -> &'static str {
    PHONES.get(id).copied().unwrap_or("?")
}

/// True for `sil` and `sp`.
pub fn is_silence(id: PhoneId) -> bool {
    id == SIL || id == SP
}

/// CMUdict as shipped with mouthsync (BSD-style licence in `assets/lexicon/LICENSE.cmudict`).
pub const BUNDLED_CMUDICT: &str = include_str!("../../../assets/lexicon/cmudict.dict");

/// Word → pronunciations (phone-id sequences). Deterministic order (`BTreeMap`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Lexicon {
    entries: BTreeMap<String, Vec<Vec<usize>>>,
}

impl Lexicon {
    /// The bundled CMUdict.
    pub fn bundled() -> Result<Self> {
        Self::parse(BUNDLED_CMUDICT, Path::new("<bundled cmudict>"))
    }

    /// Reads a dictionary in CMUdict's format (`word[(n)] PH1 PH2 ...`, `;;;` comments).
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| PhoneticsError::Io {
            path: path.to_path_buf(),
            source: e,
        })?;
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
                .map_err(|e| parse_error(origin, i + 1, e.to_string()))?;
            if pron.is_empty() {
                return Err(parse_error(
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
            return Err(parse_error(origin, 0, "the dictionary has no entries"));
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
                return Err(PhoneticsError::Invalid(format!(
                    "word `{w}` needs non-empty pronunciations"
                )));
            }
            if let Some(&p) = prons.iter().flatten().find(|&&p| p >= N_PHONES) {
                return Err(PhoneticsError::Invalid(format!(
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
            .ok_or_else(|| PhoneticsError::UnknownWord(word.to_string()))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_round_trip_and_stress_is_stripped() {
        for (i, p) in PHONES.iter().enumerate() {
            assert_eq!(phone_id(p).unwrap(), i);
            assert_eq!(phone_name(i), *p);
        }
        assert_eq!(phone_id("AH0").unwrap(), phone_id("ah").unwrap());
        assert!(matches!(
            phone_id("XX"),
            Err(PhoneticsError::UnknownPhone(_))
        ));
        assert!(is_silence(SIL) && is_silence(SP) && !is_silence(0));
        // Model files index phones by these ids.
        assert_eq!((SIL, SP, HH), (39, 40, 15));
        assert_eq!(phone_name(HH), "HH");
    }

    #[test]
    fn bundled_dictionary_has_grid_words_with_variants() {
        let lex = Lexicon::bundled().unwrap();
        assert!(lex.len() > 100_000);
        let a = lex.pronunciations("a").unwrap();
        assert_eq!(
            a,
            &[vec![phone_id("AH").unwrap()], vec![phone_id("EY").unwrap()]]
        );
        // CMUdict lists four for "with", which become two after stress stripping.
        assert_eq!(lex.pronunciations("WITH").unwrap().len(), 2);
        assert!(matches!(
            lex.pronunciations("qqqzzz"),
            Err(PhoneticsError::UnknownWord(_))
        ));
    }

    #[test]
    fn rejects_unknown_phones_with_line_number() {
        let err = Lexicon::parse("ok OW1 K EY1\nbad QX\n", Path::new("t.dict")).unwrap_err();
        assert!(err.to_string().contains("line 2"), "{err}");
    }
}
