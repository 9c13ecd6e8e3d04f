//! Who made a change: an account, by its name, or the service itself.

use super::Invalid;

/// The names the service writes as itself; no operator may use them (in any letter case).
pub const RESERVED_NAMES: [&str; 4] = ["scheduler", "drift-watch", "anonymous", "cli"];

/// An operator's name: 1 to 64 letters, digits or `.`, `_`, `-`, `@`, not a reserved name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OperatorName(String);

impl OperatorName {
    /// Validate a name as given (surrounding spaces dropped). `field` names where it came from.
    pub fn parse(field: &str, raw: &str) -> Result<Self, Invalid> {
        let name = raw.trim();
        if name.is_empty()
            || name.len() > 64
            || !name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-' | '@'))
        {
            return Err(Invalid::new(
                field,
                "must be 1 to 64 characters of letters, digits, '.', '_', '-' or '@'",
            ));
        }
        // A lookalike (`Scheduler.`, `cli@`, `anonymous_`, `drift_watch`) would read as the
        // service in the audit log: names are compared on their letters and digits alone.
        let letters = |s: &str| -> String {
            s.chars()
                .filter(char::is_ascii_alphanumeric)
                .map(|c| c.to_ascii_lowercase())
                .collect()
        };
        if RESERVED_NAMES.iter().any(|r| letters(r) == letters(name)) {
            return Err(Invalid::new(field, "is reserved for the service itself"));
        }
        Ok(Self(name.to_owned()))
    }

    /// The name.
    #[must_use]
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// The name as accounts are told apart: in lowercase (`Alice` and `alice` are one account).
    #[must_use]
    pub fn key(&self) -> String {
        self.0.to_ascii_lowercase()
    }
}

/// Who is doing something, as written in the audit log and on stored rows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Actor {
    /// An account (a person or a service's token), by its name.
    Operator(OperatorName),
    /// The scheduled jobs.
    Scheduler,
    /// The drift watch (after an ingest).
    DriftWatch,
    /// `dragfleet` commands run by hand or from cron.
    Cli,
}

impl Actor {
    /// The name recorded.
    #[must_use]
    pub fn as_str(&self) -> &str {
        match self {
            Self::Operator(n) => n.as_str(),
            Self::Scheduler => "scheduler",
            Self::DriftWatch => "drift-watch",
            Self::Cli => "cli",
        }
    }
}

impl std::fmt::Display for Actor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn operator_names_are_checked_and_reserved_names_refused_in_any_case() {
        assert_eq!(OperatorName::parse("h", " alice ").unwrap().as_str(), "alice");
        assert!(OperatorName::parse("h", "bob@example.org").is_ok());
        for bad in [
            "",
            "a b",
            "ä",
            &"x".repeat(65),
            "Scheduler",
            "CLI",
            "drift-watch",
            "scheduler.",
            "cli@",
            "anonymous_",
            "Drift_Watch",
        ] {
            let e = OperatorName::parse("name", bad).unwrap_err();
            assert_eq!(e.field, "name", "{bad:?}");
        }
    }
}
