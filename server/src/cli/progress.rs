//! Progress on a terminal: a bar or a spinner on stderr while long work runs, cleared before the
//! result is printed. Nothing is drawn when stderr is not a terminal (cron, pipes, tests) or the
//! output is JSON, so what a tool reads is only the result.

use std::io::IsTerminal as _;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A progress indicator, hidden unless shown on a terminal; cleared when dropped.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
}

/// Should progress be drawn: not for `--json`, and only when stderr is a terminal.
#[must_use]
pub fn wanted(json: bool) -> bool {
    !json && std::io::stderr().is_terminal()
}

impl Progress {
    /// A spinner with a message, ticking on its own while the caller blocks (a solver, say).
    pub fn spinner(show: bool, message: impl Into<String>) -> Self {
        let bar = if show {
            ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr())
        } else {
            ProgressBar::hidden()
        };
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
            bar.set_style(style);
        }
        bar.set_message(message.into());
        bar.enable_steady_tick(Duration::from_millis(120));
        Self { bar }
    }

    /// A bar of `len` steps; `what` names the steps ("orbit").
    pub fn bar(show: bool, len: u64, what: &str) -> Self {
        let bar = if show {
            ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr())
        } else {
            ProgressBar::hidden()
        };
        // The bar takes what the terminal's width leaves, so the line never wraps.
        let template =
            format!("{{spinner}} {what} {{pos}}/{{len}} [{{wide_bar}}] {{msg}} ({{elapsed}}, eta {{eta}})");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.enable_steady_tick(Duration::from_millis(250));
        Self { bar }
    }

    /// Move to `pos` of `len` steps (the length may grow), with a message.
    pub fn update(&self, pos: u64, len: u64, message: String) {
        if self.bar.length() != Some(len) {
            self.bar.set_length(len);
        }
        self.bar.set_position(pos);
        self.bar.set_message(message);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
