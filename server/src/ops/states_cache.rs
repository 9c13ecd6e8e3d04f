//! The states list as rendered JSON, kept per satellite and window until the satellite's tracking
//! revision moves.
//!
//! A satellite's year of states is 365 rows of 16 columns: reading and rendering them was the
//! costliest read of the service (1.4 ms of server CPU, against 0.4 ms for the satellite list), and
//! operators' dashboards and mission tooling ask for the same list again and again between two
//! tracking passes. The store raises a satellite's revision in the same transaction as every
//! change to its records, and a miss reads the revision *before* the records, so an entry is never
//! older than its revision says: a hit costs one single-row query.

use std::collections::HashMap;
use std::sync::Mutex;

use bytes::Bytes;

/// Which list: the satellite and the window's ends (µs since the Unix epoch, open ends as
/// `i64::MIN` / `i64::MAX`).
pub type StatesKey = (i64, i64, i64);

#[derive(Debug)]
struct Entry {
    revision: i64,
    json: Bytes,
    used: u64,
}

#[derive(Debug, Default)]
struct Inner {
    entries: HashMap<StatesKey, Entry>,
    bytes: usize,
    clock: u64,
}

/// Rendered states lists, at most `capacity_bytes` of them; the least recently used go first.
#[derive(Debug)]
pub struct StatesCache {
    inner: Mutex<Inner>,
    capacity_bytes: usize,
}

/// What the service keeps by default: a year of daily states renders to ~140 KB, so about two
/// hundred satellites' lists.
pub const DEFAULT_CAPACITY_BYTES: usize = 32 << 20;

impl Default for StatesCache {
    fn default() -> Self {
        Self::with_capacity(DEFAULT_CAPACITY_BYTES)
    }
}

impl StatesCache {
    /// An empty cache of at most `capacity_bytes` of JSON (0 keeps nothing).
    #[must_use]
    pub fn with_capacity(capacity_bytes: usize) -> Self {
        Self {
            inner: Mutex::new(Inner::default()),
            capacity_bytes,
        }
    }

    /// The list rendered at `revision`, if it is kept.
    pub fn get(&self, key: StatesKey, revision: i64) -> Option<Bytes> {
        let mut inner = self
            .inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        inner.clock += 1;
        let now = inner.clock;
        let e = inner.entries.get_mut(&key)?;
        if e.revision != revision {
            return None;
        }
        e.used = now;
        Some(e.json.clone())
    }

    /// Keep `json`, rendered from records read after `revision` was.
    pub fn put(&self, key: StatesKey, revision: i64, json: Bytes) {
        if json.len() > self.capacity_bytes {
            return;
        }
        let mut inner = self
            .inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        inner.clock += 1;
        let used = inner.clock;
        let len = json.len();
        if let Some(old) = inner.entries.insert(key, Entry { revision, json, used }) {
            inner.bytes -= old.json.len();
        }
        inner.bytes += len;
        while inner.bytes > self.capacity_bytes {
            let Some(oldest) = inner.entries.iter().min_by_key(|(_, e)| e.used).map(|(k, _)| *k) else {
                break;
            };
            if let Some(e) = inner.entries.remove(&oldest) {
                inner.bytes -= e.json.len();
            }
        }
    }

    /// Bytes of JSON kept.
    #[must_use]
    pub fn bytes(&self) -> usize {
        self.inner
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .bytes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_entry_is_served_only_at_its_revision() {
        let c = StatesCache::default();
        c.put((1, 0, 9), 3, Bytes::from_static(b"[1]"));
        assert_eq!(c.get((1, 0, 9), 3).as_deref(), Some(&b"[1]"[..]));
        assert_eq!(c.get((1, 0, 9), 4), None);
        assert_eq!(c.get((2, 0, 9), 3), None);
    }

    #[test]
    fn the_least_recently_used_list_goes_first_past_the_capacity() {
        let c = StatesCache::with_capacity(10);
        c.put((1, 0, 0), 0, Bytes::from_static(b"aaaa"));
        c.put((2, 0, 0), 0, Bytes::from_static(b"bbbb"));
        assert!(c.get((1, 0, 0), 0).is_some());
        c.put((3, 0, 0), 0, Bytes::from_static(b"cccc"));
        assert!(c.get((2, 0, 0), 0).is_none(), "2 was used least recently");
        assert!(c.get((1, 0, 0), 0).is_some() && c.get((3, 0, 0), 0).is_some());
        assert_eq!(c.bytes(), 8);
        c.put((4, 0, 0), 0, Bytes::from_static(b"too long to keep"));
        assert_eq!(c.bytes(), 8);
    }
}
