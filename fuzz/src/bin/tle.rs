//! AFL++ target `tle`: see fuzz/README.md.

fn main() {
    afl::fuzz!(|data: &[u8]| {
        dragfleet_fuzz::properties::check(dragfleet_fuzz::properties::Target::Tle, data);
    });
}
