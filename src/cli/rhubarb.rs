//! The Rhubarb Lip Sync entry point: the binary started under the name `rhubarb` (a symlink or
//! a copy named so) is `mouthsync cues` with Rhubarb's version line, so integrations that run
//! `rhubarb ARGS FILE` work unchanged.

use std::ffi::OsString;
use std::path::Path;

/// The Rhubarb release whose command line, formats and status events `cues` follows.
pub const RHUBARB_VERSION: &str = "1.13.0";

/// What `rhubarb --version` and `mouthsync cues --version` print (Rhubarb's layout; its
/// After Effects script looks for "Rhubarb Lip Sync version 1.x.y" with x ≥ 9).
pub fn version_text() -> String {
    format!(
        "\nRhubarb Lip Sync version {RHUBARB_VERSION} (mouthsync {})\n\n",
        env!("CARGO_PKG_VERSION")
    )
}

/// What the command line asks for.
pub enum Entry {
    /// Parse these arguments (`cues` inserted when started as `rhubarb`).
    Run(Vec<OsString>),
    /// Print [`version_text`].
    Version,
}

/// Whether the program was started under the name `rhubarb` (`rhubarb.exe`).
fn started_as_rhubarb(argv0: &OsString) -> bool {
    Path::new(argv0)
        .file_stem()
        .and_then(|s| s.to_str())
        .is_some_and(|s| s.eq_ignore_ascii_case("rhubarb"))
}

/// Reads the raw command line.
pub fn entry(mut args: Vec<OsString>) -> Entry {
    if args.first().is_some_and(started_as_rhubarb) {
        args.insert(1, OsString::from("cues"));
    }
    let cues = args.get(1).is_some_and(|a| a == "cues");
    let version = args
        .iter()
        .skip(2)
        .take_while(|a| *a != "--")
        .any(|a| a == "--version");
    if cues && version {
        Entry::Version
    } else {
        Entry::Run(args)
    }
}

/// Whether the command line asks for Rhubarb's JSON status events (so that even a usage error
/// is reported as one).
pub fn machine_readable(args: &[OsString]) -> bool {
    args.iter()
        .take_while(|a| *a != "--")
        .any(|a| a == "--machineReadable" || a == "--machine-readable")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<OsString> {
        a.iter().map(OsString::from).collect()
    }

    #[test]
    fn rhubarb_is_cues_and_answers_its_version() {
        match entry(args(&["/usr/local/bin/rhubarb", "-f", "json", "a.wav"])) {
            Entry::Run(a) => assert_eq!(
                a,
                args(&["/usr/local/bin/rhubarb", "cues", "-f", "json", "a.wav"])
            ),
            Entry::Version => panic!("not a version request"),
        }
        assert!(matches!(
            entry(args(&["/opt/rhubarb/Rhubarb.exe", "--version"])),
            Entry::Version
        ));
        assert!(matches!(
            entry(args(&["mouthsync", "cues", "--version"])),
            Entry::Version
        ));
        assert!(matches!(
            entry(args(&["mouthsync", "--version"])),
            Entry::Run(_)
        ));
        assert!(matches!(
            entry(args(&["mouthsync", "cues", "--", "--version"])),
            Entry::Run(_)
        ));
        let v = version_text();
        let at = v.find("Rhubarb Lip Sync version 1.").unwrap();
        let minor: u32 = v[at + 27..].split('.').next().unwrap().parse().unwrap();
        assert!(minor >= 9);
    }
}
