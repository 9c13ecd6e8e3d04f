#![allow(clippy::unwrap_used, clippy::expect_used)]
//! openapi.yaml is the contract: every route the router serves is documented there, with the
//! same methods, and nothing is documented that the router does not serve. (Response bodies are
//! validated against its schemas by every request of `tests/api.rs`.)

use std::collections::BTreeSet;

use serde_json::Value;

#[test]
fn every_route_the_router_serves_is_in_openapi_yaml_and_back() {
    let doc: Value = serde_norway::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../openapi.yaml")).unwrap(),
    )
    .unwrap();
    assert_eq!(doc["openapi"].as_str().map(|v| v.starts_with("3.1")), Some(true));
    let mut served = BTreeSet::new();
    for (path, methods, _) in dragfleet::api::routes() {
        for m in methods {
            served.insert((path.to_owned(), m.to_ascii_lowercase()));
        }
    }
    let mut documented = BTreeSet::new();
    for (path, item) in doc["paths"].as_object().unwrap() {
        for m in ["get", "put", "post", "delete", "patch"] {
            if item.get(m).is_some() {
                documented.insert((path.clone(), m.to_owned()));
            }
        }
    }
    let missing: Vec<_> = served.difference(&documented).collect();
    let extra: Vec<_> = documented.difference(&served).collect();
    assert!(missing.is_empty(), "served but not in openapi.yaml: {missing:?}");
    assert!(extra.is_empty(), "in openapi.yaml but not served: {extra:?}");
}
