//! The phone set: the 39 ARPAbet phones of CMUdict plus `sil` (silence) and `sp` (short pause),
//! from `mouthsync-phonetics` (one table for every crate).

use crate::error::Result;

pub use mouthsync_phonetics::{is_silence, phone_name, PhoneId, N_PHONES, PHONES, SIL, SP};

/// Looks a phone up by name; CMUdict stress digits (`AH0`) are stripped, case is ignored.
pub fn phone_id(name: &str) -> Result<PhoneId> {
    Ok(mouthsync_phonetics::phone_id(name)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    // The table itself is tested in mouthsync-phonetics; here, the library's error type.
    #[test]
    fn unknown_phones_are_the_librarys_error() {
        assert_eq!(phone_id("ey1").unwrap(), 12);
        assert!(matches!(
            phone_id("QQ"),
            Err(crate::error::Error::UnknownPhone(_))
        ));
    }
}
