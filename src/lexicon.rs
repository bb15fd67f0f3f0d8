//! The pronouncing dictionary: CMUdict, stress stripped, with alternative pronunciations kept
//! (the forced aligner picks among them, as HVite does).

use crate::error::{Error, Result};
use crate::phones::{phone_id, PhoneId};
use std::collections::HashMap;
use std::path::Path;

/// CMUdict as shipped with mouthsync (BSD-style licence in `assets/lexicon/LICENSE.cmudict`).
pub const BUNDLED_CMUDICT: &str = include_str!("../assets/lexicon/cmudict.dict");

/// Word → pronunciations (phone-id sequences), lower-case words.
#[derive(Debug, Clone, Default)]
pub struct Lexicon {
    entries: HashMap<String, Vec<Vec<PhoneId>>>,
}

impl Lexicon {
    /// The bundled CMUdict.
    pub fn bundled() -> Result<Self> {
        Self::parse(BUNDLED_CMUDICT, Path::new("<bundled cmudict>"))
    }

    /// Reads a dictionary in CMUdict's format from a file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::parse(&text, path)
    }

    /// Parses CMUdict's format: `word[(n)] PH1 PH2 ... [# comment]`.
    pub fn parse(text: &str, origin: &Path) -> Result<Self> {
        let mut entries: HashMap<String, Vec<Vec<PhoneId>>> = HashMap::new();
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
                .map_err(|e| Error::Parse {
                    path: origin.to_path_buf(),
                    line: i + 1,
                    msg: e.to_string(),
                })?;
            if pron.is_empty() {
                return Err(Error::Parse {
                    path: origin.to_path_buf(),
                    line: i + 1,
                    msg: format!("word `{word}` has no phones"),
                });
            }
            let prons = entries.entry(word.to_lowercase()).or_default();
            if !prons.contains(&pron) {
                prons.push(pron);
            }
        }
        if entries.is_empty() {
            return Err(Error::bad_file(origin, "the dictionary has no entries"));
        }
        Ok(Lexicon { entries })
    }

    /// All pronunciations of a word (case-insensitive).
    pub fn pronunciations(&self, word: &str) -> Result<&[Vec<PhoneId>]> {
        self.entries
            .get(&word.to_lowercase())
            .map(|v| v.as_slice())
            .ok_or_else(|| Error::UnknownWord {
                word: word.to_string(),
            })
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phones::phone_id as p;

    #[test]
    fn bundled_dictionary_has_grid_words_with_variants() {
        let lex = Lexicon::bundled().unwrap();
        assert!(lex.len() > 100_000);
        let a = lex.pronunciations("a").unwrap();
        assert_eq!(a, &[vec![p("AH").unwrap()], vec![p("EY").unwrap()]]);
        let with = lex.pronunciations("WITH").unwrap();
        // CMUdict lists four, which become two after stress stripping.
        assert_eq!(with.len(), 2);
        assert!(lex.pronunciations("qqqzzz").is_err());
    }

    #[test]
    fn rejects_unknown_phones_with_line_number() {
        let err = Lexicon::parse("ok OW1 K EY1\nbad QX\n", Path::new("t.dict")).unwrap_err();
        assert!(err.to_string().contains("line 2"), "{err}");
    }
}
