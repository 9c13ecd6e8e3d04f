//! The domain: what dragfleet stores and reasons about — satellites, tracking records,
//! formations, plans, command plans, jobs, the audit log — as typed values, validated once where
//! they are built, with serde for the documents stored as JSON. No I/O: `storage` persists these
//! types, `ops` computes with them, `api` and `cli` show them.
//!
//! A new stored kind of thing gets its type here, its table in `migrations/` and its queries in
//! `storage`.

pub mod account;
pub mod actor;
pub mod alarm;
pub mod audit;
pub mod cadence;
pub mod command_plan;
pub mod drag;
pub mod drift;
pub mod formation;
pub mod job;
pub mod plan;
pub mod satellite;
pub mod tracking;

pub use flight_dynamics::time::Epoch;

/// A field that failed validation: which one, and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field}: {reason}")]
pub struct Invalid {
    /// The field, as the client named it (`members[0].l`, `name`, a query parameter).
    pub field: String,
    /// What is wrong, and what would be right.
    pub reason: String,
}

impl Invalid {
    /// A field and its reason.
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

/// Refuse text with control characters (NUL, the other C0 and C1 controls, DEL): names and
/// labels are one line of printable text, and PostgreSQL cannot store NUL at all, so both backends
/// refuse them here alike.
pub fn check_printable(field: &str, text: &str) -> Result<(), Invalid> {
    match text.chars().find(|c| c.is_control()) {
        Some(c) => Err(Invalid::new(
            field,
            format!(
                "must not contain control characters (found U+{:04X})",
                u32::from(c)
            ),
        )),
        None => Ok(()),
    }
}

/// A value that is not one of an enumeration's names (a stored row that no longer parses, or a
/// client's word): the word and the names accepted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{word:?} is not one of {}", expected.join(", "))]
pub struct UnknownName {
    /// What was given.
    pub word: String,
    /// The accepted names.
    pub expected: &'static [&'static str],
}

/// `as_str`, `FromStr` and `Display` for a field-less enum from (variant, name) pairs, the names
/// being how the enum is written in storage and on the wire.
macro_rules! named_enum {
    ($t:ty { $($v:ident => $n:literal),+ $(,)? }) => {
        impl $t {
            /// Every value.
            pub const ALL: &'static [$t] = &[$(<$t>::$v),+];

            /// The name stored and sent.
            #[must_use]
            pub fn as_str(&self) -> &'static str {
                match self {
                    $(Self::$v => $n),+
                }
            }
        }

        impl std::str::FromStr for $t {
            type Err = $crate::model::UnknownName;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                match s {
                    $($n => Ok(Self::$v),)+
                    _ => Err($crate::model::UnknownName {
                        word: s.to_owned(),
                        expected: &[$($n),+],
                    }),
                }
            }
        }

        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl serde::Serialize for $t {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.as_str())
            }
        }

        impl<'de> serde::Deserialize<'de> for $t {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let word = <std::borrow::Cow<'de, str>>::deserialize(d)?;
                word.parse().map_err(serde::de::Error::custom)
            }
        }
    };
}
pub(crate) use named_enum;
