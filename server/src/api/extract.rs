//! Extractors: JSON bodies and query strings whose failures are problems naming the field, path
//! ids, instants in query parameters. (Who is calling: `auth::Caller`.)

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::header;
use serde::de::DeserializeOwned;

use super::ApiError;
use crate::model::Epoch;

/// Query parameters whose rejections (unknown or mistyped parameters) become problem+json.
#[derive(Debug, axum::extract::FromRequestParts)]
#[from_request(via(axum::extract::Query), rejection(ApiError))]
pub struct QueryParams<T>(pub T);

/// A JSON body (Content-Type `application/json`), read into `T` with the failing field named.
#[derive(Debug)]
pub struct JsonBody<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for JsonBody<T> {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, ApiError> {
        let is_json = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.split(';').next())
            .map(|v| v.trim().to_ascii_lowercase())
            .is_some_and(|m| m == "application/json" || m.ends_with("+json"));
        if !is_json {
            return Err(ApiError::UnsupportedMediaType(
                "expected Content-Type: application/json".into(),
            ));
        }
        let bytes = Bytes::from_request(req, state).await?;
        parse_json(&bytes).map(Self)
    }
}

/// Read JSON into `T`. A field of the wrong type or not known is named by its path
/// (`members[0].l`); a missing field by its path and name; bad syntax is a malformed request.
pub fn parse_json<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    let de = &mut serde_json::Deserializer::from_slice(bytes);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if inner.classify() != serde_json::error::Category::Data {
            return ApiError::BadRequest(inner.to_string());
        }
        // A body that is an array where an object belongs is malformed as a whole.
        let container = if path == "." || path.starts_with('[') {
            None
        } else {
            Some(path)
        };
        match (missing_field(&inner), container) {
            (Some(name), Some(at)) => ApiError::field(format!("{at}.{name}"), "is required"),
            (Some(name), None) => ApiError::field(name, "is required"),
            (None, Some(at)) => ApiError::field(at, inner.to_string()),
            (None, None) => ApiError::BadRequest(inner.to_string()),
        }
    })
}

/// The field a "missing field" error is about. serde reports a missing field only through
/// `de::Error::missing_field`, whose message is fixed as "missing field `NAME`"; the path of
/// `serde_path_to_error` then points at the containing object.
fn missing_field(e: &serde_json::Error) -> Option<String> {
    let text = e.to_string();
    let rest = text.strip_prefix("missing field `")?;
    rest.split_once('`').map(|(name, _)| name.to_owned())
}

/// A path id: a positive integer, or the thing does not exist.
pub fn parse_id(raw: &str, what: &str) -> Result<i64, ApiError> {
    raw.parse::<i64>().ok().filter(|v| *v > 0).ok_or_else(|| {
        ApiError::Ops(crate::ops::OpsError::NotFound(format!(
            "{what} {raw:?} does not exist"
        )))
    })
}

/// An instant given as a query parameter, the parameter named when it is not one.
pub fn instant(field: &str, raw: Option<&str>) -> Result<Option<Epoch>, ApiError> {
    raw.map(|t| Epoch::parse(t).map_err(|e| ApiError::field(field, e.to_string())))
        .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Member {
        satellite_id: i64,
        l: Option<f64>,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Doc {
        name: String,
        members: Vec<Member>,
    }

    fn field_of(body: &str) -> Option<String> {
        match parse_json::<Doc>(body.as_bytes()) {
            Err(ApiError::Ops(crate::ops::OpsError::Invalid { field, .. })) => Some(field),
            _ => None,
        }
    }

    #[test]
    fn json_failures_name_the_field_by_its_path() {
        assert_eq!(field_of(r#"{"members": []}"#).as_deref(), Some("name"));
        assert_eq!(
            field_of(r#"{"name": "x", "members": [{}]}"#).as_deref(),
            Some("members[0].satellite_id")
        );
        assert_eq!(
            field_of(r#"{"name": "x", "members": [{"satellite_id": "a"}]}"#).as_deref(),
            Some("members[0].satellite_id")
        );
        assert_eq!(
            field_of(r#"{"name": "x", "members": [], "bogus": 1}"#).as_deref(),
            Some("bogus")
        );
        assert!(matches!(parse_json::<Doc>(b"{"), Err(ApiError::BadRequest(_))));
        assert!(matches!(parse_json::<Doc>(b"[1]"), Err(ApiError::BadRequest(_))));
    }
}
