//! Id lists: one id a line; blank lines and `#` comments are ignored.

use crate::error::{read_text, DataError, Result};
use std::path::Path;

/// The ids of an id list's text, in order; `origin` names it in errors. A list without ids is
/// an error.
pub fn parse_ids(text: &str, origin: &Path) -> Result<Vec<String>> {
    let ids: Vec<String> = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .map(str::to_string)
        .collect();
    if ids.is_empty() {
        return Err(DataError::parse(origin, 0, "no ids"));
    }
    Ok(ids)
}

/// Reads an id list.
pub fn read_ids(path: &Path) -> Result<Vec<String>> {
    parse_ids(&read_text(path)?, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_and_blank_lines_are_not_ids() {
        let p = Path::new("ids.txt");
        let ids = parse_ids("# dev split\nbbaf2n\n\n  bbas3a  # the example\n", p).unwrap();
        assert_eq!(ids, ["bbaf2n", "bbas3a"]);
        assert!(matches!(
            parse_ids("# none\n\n", p),
            Err(DataError::Parse { line: 0, .. })
        ));
        assert!(matches!(
            read_ids(Path::new("/nonexistent/ids.txt")),
            Err(DataError::Io { .. })
        ));
    }
}
