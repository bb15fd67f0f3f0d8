//! The phone set: the 39 ARPAbet phones of CMUdict plus `sil` (silence) and `sp` (short pause).

use crate::error::{Error, Result};

/// The 39 ARPAbet phones, in CMUdict's order, then the two non-speech units.
pub const PHONES: [&str; 41] = [
    "AA", "AE", "AH", "AO", "AW", "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH",
    "IH", "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S", "SH", "T", "TH", "UH",
    "UW", "V", "W", "Y", "Z", "ZH", "sil", "sp",
];

/// Number of phones (41).
pub const N_PHONES: usize = PHONES.len();

/// A phone's index into [`PHONES`].
pub type PhoneId = usize;

pub const SIL: PhoneId = 39;
pub const SP: PhoneId = 40;

/// Looks a phone up by name; CMUdict stress digits (`AH0`) are stripped, case is ignored
/// for the ARPAbet phones.
pub fn phone_id(name: &str) -> Result<PhoneId> {
    let base = name.trim_end_matches(|c: char| c.is_ascii_digit());
    if base == "sil" || base == "sp" {
        return Ok(if base == "sil" { SIL } else { SP });
    }
    let upper = base.to_ascii_uppercase();
    PHONES[..39]
        .iter()
        .position(|p| *p == upper)
        .ok_or_else(|| Error::UnknownPhone(name.to_string()))
}

/// The phone's name.
pub fn phone_name(id: PhoneId) -> &'static str {
    PHONES.get(id).copied().unwrap_or("?")
}

/// True for `sil` and `sp`.
pub fn is_silence(id: PhoneId) -> bool {
    id == SIL || id == SP
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn ids_round_trip_and_stress_is_stripped() {
        for (i, p) in PHONES.iter().enumerate() {
            assert_eq!(phone_id(p).unwrap(), i);
        }
        assert_eq!(phone_id("AH0").unwrap(), phone_id("AH").unwrap());
        assert_eq!(phone_id("ey1").unwrap(), 12);
        assert!(phone_id("QQ").is_err());
        assert_eq!(phone_name(SIL), "sil");
    }
}
