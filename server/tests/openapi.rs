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
    // Each (path, method) with the role it needs: the route table's and openapi.yaml's
    // `x-dragfleet-role` must be the same, and only public operations drop the security.
    let mut served = BTreeSet::new();
    for (path, methods, _) in dragfleet::api::routes() {
        for (m, access) in methods {
            served.insert((
                path.to_owned(),
                m.to_ascii_lowercase(),
                access.as_str().to_owned(),
            ));
        }
    }
    assert!(
        doc["security"].as_array().is_some_and(|s| !s.is_empty()),
        "a global security requirement"
    );
    let mut documented = BTreeSet::new();
    for (path, item) in doc["paths"].as_object().unwrap() {
        for m in ["get", "put", "post", "delete", "patch"] {
            if let Some(op) = item.get(m) {
                let role = op["x-dragfleet-role"].as_str().unwrap_or("(none)").to_owned();
                let open = op["security"].as_array().is_some_and(Vec::is_empty);
                assert_eq!(
                    open,
                    role == "public",
                    "{m} {path}: security [] exactly when public"
                );
                documented.insert((path.clone(), m.to_owned(), role));
            }
        }
    }
    let missing: Vec<_> = served.difference(&documented).collect();
    let extra: Vec<_> = documented.difference(&served).collect();
    assert!(missing.is_empty(), "served but not in openapi.yaml: {missing:?}");
    assert!(extra.is_empty(), "in openapi.yaml but not served: {extra:?}");
}
