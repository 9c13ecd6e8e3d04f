//! `dragfleet serve` as a real process on port 0, spoken to over plain TCP (HTTP/1.1).

use std::cell::RefCell;
use std::collections::HashMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, ExitStatus, Stdio};

use serde_json::Value;

/// A running `dragfleet serve`; killed when dropped, or stopped gracefully with [`Self::stop`].
pub struct ServeProcess {
    child: Option<Child>,
    /// `host:port` it listens on.
    pub addr: String,
    /// The database it serves.
    pub db_url: String,
    tokens: RefCell<HashMap<String, String>>,
    _dir: Option<tempfile::TempDir>,
}

/// The account requests act as unless they carry their own Authorization.
pub const PROCESS_USER: &str = "tester";

/// A bearer token for `name` (an admin account made when there is none), from
/// `dragfleet token create` against `db_url`, as an operator would get one.
pub fn cli_token(db_url: &str, name: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args([
            "token",
            "create",
            "--name",
            name,
            "--role",
            "admin",
            "--database-url",
            db_url,
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).trim().to_owned();
    if out.status.success() {
        return text;
    }
    // The account exists with another role: a token for it as it is.
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["token", "create", "--name", name, "--database-url", db_url])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "token create {name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).trim().to_owned()
}

impl ServeProcess {
    /// Serve `db_url` with extra environment variables.
    pub fn start(db_url: &str, env: &[(&str, &str)]) -> Self {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_dragfleet"));
        cmd.args(["serve", "--bind", "127.0.0.1:0", "--database-url", db_url])
            .env("RUST_LOG", "warn")
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit());
        for (k, v) in env {
            cmd.env(k, v);
        }
        let mut child = cmd.spawn().unwrap();
        let mut line = String::new();
        let mut out = BufReader::new(child.stdout.take().unwrap());
        out.read_line(&mut line).unwrap();
        // The server may print more (the first-admin hint on an empty database): keep reading, so
        // a closed pipe never fails its println!.
        std::thread::spawn(move || std::io::copy(&mut out, &mut std::io::sink()));
        // "dragfleet listening on http://127.0.0.1:PORT (sqlite database)"
        let addr = line
            .split("http://")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .unwrap_or_else(|| panic!("{line}"))
            .to_owned();
        Self {
            child: Some(child),
            addr,
            db_url: db_url.to_owned(),
            tokens: RefCell::default(),
            _dir: None,
        }
    }

    /// Serve a fresh SQLite file in a temporary directory (removed with the server).
    pub fn start_sqlite(env: &[(&str, &str)]) -> Self {
        let dir = tempfile::tempdir().unwrap();
        let url = format!("sqlite://{}", dir.path().join("dragfleet.db").display());
        let mut s = Self::start(&url, env);
        s._dir = Some(dir);
        s
    }

    /// `http://host:port`.
    pub fn base_url(&self) -> String {
        format!("http://{}", self.addr)
    }

    /// `Bearer <token>` of the admin account `user` (made on first use).
    pub fn bearer(&self, user: &str) -> String {
        let mut tokens = self.tokens.borrow_mut();
        let t = tokens
            .entry(user.to_owned())
            .or_insert_with(|| cli_token(&self.db_url, user));
        format!("Bearer {t}")
    }

    /// One request: (status, head, body), a chunked body decoded. Signed as [`PROCESS_USER`]
    /// unless `headers` carry an Authorization (an empty one sends none).
    pub fn exchange(
        &self,
        method: &str,
        path: &str,
        headers: &[(&str, &str)],
        body: &str,
    ) -> (u16, String, String) {
        let mut s = TcpStream::connect(&self.addr).unwrap();
        let mut head = format!(
            "{method} {path} HTTP/1.1\r\nHost: {}\r\nContent-Length: {}\r\nConnection: close\r\n",
            self.addr,
            body.len()
        );
        let own_auth = headers
            .iter()
            .any(|(k, _)| k.eq_ignore_ascii_case("authorization"));
        if !own_auth {
            head.push_str(&format!("Authorization: {}\r\n", self.bearer(PROCESS_USER)));
        }
        for (k, v) in headers {
            if !(k.eq_ignore_ascii_case("authorization") && v.is_empty()) {
                head.push_str(&format!("{k}: {v}\r\n"));
            }
        }
        write!(s, "{head}\r\n{body}").unwrap();
        // A handler that ignores the body may answer before reading it; closing then can reset
        // the connection after the whole answer arrived: keep what was read.
        let mut resp = Vec::new();
        let mut buf = [0_u8; 16 * 1024];
        loop {
            match s.read(&mut buf) {
                Ok(0) => break,
                Ok(n) => resp.extend_from_slice(&buf[..n]),
                Err(e) if !resp.is_empty() && e.kind() == std::io::ErrorKind::ConnectionReset => break,
                Err(e) => panic!("{method} {path}: {e}"),
            }
        }
        let resp = String::from_utf8_lossy(&resp).into_owned();
        let status = resp.split_whitespace().nth(1).unwrap().parse().unwrap();
        let (head, body) = resp.split_once("\r\n\r\n").unwrap_or((&resp, ""));
        let body = if head.to_ascii_lowercase().contains("transfer-encoding: chunked") {
            dechunk(body)
        } else {
            body.to_owned()
        };
        (status, head.to_owned(), body)
    }

    /// One request: (status, body).
    pub fn request(&self, method: &str, path: &str, headers: &[(&str, &str)], body: &str) -> (u16, String) {
        let (s, _, b) = self.exchange(method, path, headers, body);
        (s, b)
    }

    /// A JSON request as the admin account `user` (none: [`PROCESS_USER`]) that must answer
    /// `want`; the parsed body.
    pub fn json(&self, method: &str, path: &str, user: Option<&str>, body: &Value, want: u16) -> Value {
        let auth = self.bearer(user.unwrap_or(PROCESS_USER));
        let headers = [
            ("Content-Type", "application/json"),
            ("Authorization", auth.as_str()),
        ];
        let (s, text) = self.request(method, path, &headers, &body.to_string());
        assert_eq!(s, want, "{method} {path}: {text}");
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{method} {path}: {e}: {text}"))
    }

    /// GET a JSON document (any status).
    pub fn get_json(&self, path: &str) -> Value {
        let (_, text) = self.request("GET", path, &[], "");
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("GET {path}: {e}: {text}"))
    }

    /// SIGKILL and wait: no shutdown at all (a crash, or the power going).
    pub fn kill(&mut self) {
        if let Some(mut c) = self.child.take() {
            c.kill().unwrap();
            let _ = c.wait();
        }
    }

    /// SIGTERM and wait: graceful shutdown's exit status.
    pub fn stop(mut self) -> ExitStatus {
        let mut child = self.child.take().unwrap();
        Command::new("kill")
            .args(["-TERM", &child.id().to_string()])
            .status()
            .unwrap();
        child.wait().unwrap()
    }
}

impl Drop for ServeProcess {
    fn drop(&mut self) {
        if let Some(mut c) = self.child.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

fn dechunk(body: &str) -> String {
    let mut out = String::new();
    let mut rest = body;
    while let Some((size, tail)) = rest.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        if n == 0 || tail.len() < n {
            break;
        }
        out.push_str(&tail[..n]);
        rest = tail[n..].trim_start_matches("\r\n");
    }
    out
}
