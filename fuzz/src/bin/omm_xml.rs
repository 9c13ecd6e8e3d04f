//! AFL++ target `omm_xml`: see fuzz/README.md.

fn main() {
    afl::fuzz!(|data: &[u8]| {
        dragfleet_fuzz::properties::check(dragfleet_fuzz::properties::Target::OmmXml, data);
    });
}
