//! Two- and three-line element sets: column format, checksums, Alpha-5 catalog numbers.

use super::{ParsedRecord, RecordError, sgp4_state};
use crate::model::satellite::parse_alpha5;
use crate::model::tracking::RecordFormat;

/// The TLE checksum of the first 68 columns: digits count their value, '-' counts 1.
#[must_use]
pub fn checksum(line: &str) -> u32 {
    line.chars()
        .take(68)
        .map(|c| match c {
            '0'..='9' => c as u32 - '0' as u32,
            '-' => 1,
            _ => 0,
        })
        .sum::<u32>()
        % 10
}

fn check_line(line: &str, n: usize, expect: char) -> Result<(), RecordError> {
    let err = |column, field: &str, message: String| RecordError {
        line: n,
        column: Some(column),
        field: Some(field.to_owned()),
        message,
    };
    if !line.is_ascii() {
        return Err(err(1, "line", "contains non-ASCII characters".into()));
    }
    if line.len() != 69 {
        return Err(err(
            1,
            "line",
            format!("line {expect} must be 69 columns, got {}", line.len()),
        ));
    }
    if !line.starts_with(expect) || line.as_bytes()[1] != b' ' {
        return Err(err(
            1,
            "line_number",
            format!("expected line number {expect} in column 1"),
        ));
    }
    let stated = line.as_bytes()[68];
    if !stated.is_ascii_digit() {
        return Err(err(69, "checksum", "column 69 must be the checksum digit".into()));
    }
    let computed = checksum(line);
    if u32::from(stated - b'0') != computed {
        return Err(err(
            69,
            "checksum",
            format!(
                "checksum {} does not match the computed {computed}",
                stated as char
            ),
        ));
    }
    Ok(())
}

/// Parse TLE / 3LE text: many sets, optional name lines (with or without a leading "0 ").
/// Each set gives one result; `line` numbers are 1-based in `text`.
#[must_use]
pub fn parse_tle_text(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches(['\r', ' '])))
        .filter(|(_, l)| !l.trim().is_empty())
        .collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let (n, l) = lines[i];
        let mut name = None;
        let next_is_line_2 = lines.get(i + 1).is_some_and(|(_, nl)| nl.starts_with("2 "));
        let (n1, l1) = if l.starts_with("1 ") && (l.len() == 69 || next_is_line_2) {
            (n, l)
        } else {
            // A name line must be followed by line 1.
            name = Some(l.strip_prefix("0 ").unwrap_or(l).trim().to_owned());
            i += 1;
            match lines.get(i) {
                Some(&(n1, l1)) if l1.starts_with('1') => (n1, l1),
                _ => {
                    out.push(Err(RecordError {
                        line: n,
                        column: Some(1),
                        field: Some("line_number".into()),
                        message: "expected a TLE line 1 after this name line".into(),
                    }));
                    continue;
                }
            }
        };
        let Some(&(n2, l2)) = lines.get(i + 1) else {
            out.push(Err(RecordError {
                line: n1,
                column: None,
                field: Some("line_2".into()),
                message: "line 2 is missing".into(),
            }));
            break;
        };
        i += 2;
        let raw = match &name {
            Some(nm) => format!("{nm}\n{l1}\n{l2}"),
            None => format!("{l1}\n{l2}"),
        };
        out.push(parse_set(name, l1, n1, l2, n2, raw).map(|mut r| {
            r.line = n;
            r
        }));
    }
    out
}

fn parse_set(
    name: Option<String>,
    l1: &str,
    n1: usize,
    l2: &str,
    n2: usize,
    raw: String,
) -> Result<ParsedRecord, RecordError> {
    check_line(l1, n1, '1')?;
    check_line(l2, n2, '2')?;
    let cat = |l: &str, n: usize| {
        parse_alpha5(&l[2..7]).map_err(|m| RecordError {
            line: n,
            column: Some(3),
            field: Some("catalog_number".into()),
            message: m,
        })
    };
    let c1 = cat(l1, n1)?;
    let c2 = cat(l2, n2)?;
    if c1 != c2 {
        return Err(RecordError {
            line: n2,
            column: Some(3),
            field: Some("catalog_number".into()),
            message: format!("line 2 catalog number {c2} differs from line 1's {c1}"),
        });
    }
    // SGP4 initialization wants a numeric catalog field: give it zeros (the number is ours).
    let fix = |l: &str| {
        let mut s = format!("{}00000{}", &l[..2], &l[7..68]);
        let c = checksum(&s);
        s.push(char::from(b'0' + c as u8));
        s
    };
    let elements =
        sgp4::Elements::from_tle(name.clone(), fix(l1).as_bytes(), fix(l2).as_bytes()).map_err(|e| {
            RecordError {
                line: n1,
                column: None,
                field: Some("elements".into()),
                message: format!("not a valid element set: {e}"),
            }
        })?;
    sgp4_state(&elements, RecordFormat::Tle, raw, Some(c1), name, n1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checksum_counts_minus_as_one() {
        // ISS TLE from Vallado's SGP4 test set (line 1 checksum 7).
        let l1 = "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
        assert_eq!(checksum(l1), 7);
    }
}
