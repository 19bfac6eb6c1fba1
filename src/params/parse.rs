//! Text → validated values: every input path ends here, each value not used as given noticed.

use super::key;
use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::contact::{preset, Shape, PRESETS};
use crate::text::{read_typed_number, Arg, NoticeCode, Typed};

use super::constraints::{
    keep_band_inside, keep_elongated, keep_limits_ordered, keep_tablet_in_batch, Asked,
};
use super::limits::{default_force_n, force_limit_n};
use super::presets::default_preset_for;
use super::row::{Kind, Spec, Value};
use super::shell_keys::SHELL_KEYS;
use super::table::{spec, CUSTOM, PARAMS};
use super::{Notice, Params};

/// The most unknown keys a notice names.
const MAX_UNKNOWN_NAMED: usize = 8;

/// A value that a bound's last bit moved (a limit computed again for a new material, or a
/// force written at the old one): within this relative distance of the bound, it is the bound,
/// without a notice (issue 31: "F = 0.250638 N is outside 0 N … 0.2506 N").
const BOUND_SLACK: f64 = 1e-12;

/// Parses key/value pairs into validated params. Later pairs win over earlier ones; a preset
/// supplies the material, explicit values override it; every value not used as given is noticed.
pub fn parse(pairs: &[(String, String)]) -> (Params, Vec<Notice>) {
    let mut notices = Vec::new();
    let mut values: BTreeMap<&str, &str> = BTreeMap::new();
    let mut unknown: Vec<&str> = Vec::new();
    for (k, v) in pairs {
        match spec(k) {
            Some(s) => {
                let v = v.trim();
                match values.get(s.key) {
                    // A malformed value falls back to the key's earlier one (in an update: the
                    // current state), so nothing already entered is lost.
                    Some(previous) if !well_formed(s, v) => notices.push(
                        ambiguous_notice(s, v, Arg::echo(previous)).unwrap_or_else(|| {
                            Notice::new(
                                s.key,
                                NoticeCode::MalformedKept,
                                vec![
                                    ("key", Arg::text(s.key)),
                                    ("given", Arg::text(shorten(v))),
                                    ("kept", Arg::echo(previous)),
                                ],
                            )
                        }),
                    ),
                    _ => {
                        // A malformed value a later one replaces is named too (found by
                        // tests/e2e/fuzz.test.mjs, seed 13 in WebKit: `h=--1&h=0.35` said nothing).
                        if let Some(previous) =
                            values.get(s.key).copied().filter(|p| !well_formed(s, p))
                        {
                            notices.push(Notice::new(
                                s.key,
                                NoticeCode::MalformedReplaced,
                                vec![
                                    ("key", Arg::text(s.key)),
                                    ("given", Arg::text(shorten(previous))),
                                    ("used", Arg::echo(&shorten(v))),
                                ],
                            ));
                        }
                        values.insert(s.key, v);
                    }
                }
            }
            None if SHELL_KEYS.iter().any(|s| s.key == k) => {
                notices.extend(check_shell_key(k, v));
            }
            None if unknown.contains(&k.as_str()) => {}
            None => unknown.push(k),
        }
    }
    if !unknown.is_empty() {
        // At most a few names, each short: a link of a thousand keys is one line, not a page.
        let mut names: Vec<String> = unknown
            .iter()
            .take(MAX_UNKNOWN_NAMED)
            .map(|k| shorten(k))
            .collect();
        if unknown.len() > MAX_UNKNOWN_NAMED {
            names.push(format!("… ({} in all)", unknown.len()));
        }
        notices.push(Notice::new(
            names.join(", "),
            NoticeCode::UnknownKeys,
            vec![("keys", Arg::text(names.join(", ")))],
        ));
    }

    // Shape and preset first: they decide the defaults of everything else.
    let shape = match values.get(key::SHAPE) {
        Some(v) => match Shape::from_id(v) {
            Some(s) => Some(s),
            None => {
                notices.push(choice_notice(key::SHAPE, v, "sphere"));
                None
            }
        },
        None => None,
    };
    let custom = values.get(key::PRESET) == Some(&CUSTOM);
    let chosen_preset = match values.get(key::PRESET) {
        Some(&CUSTOM) | None => None,
        Some(v) => match preset(v) {
            Some(p) => Some(p),
            None => {
                let fallback = default_preset_for(shape);
                notices.push(choice_notice(key::PRESET, v, fallback.id));
                Some(fallback)
            }
        },
    };
    if let (Some(s), Some(p)) = (shape, chosen_preset) {
        // The explicit shape wins; the preset's material still fills in what is not given.
        if !p.shape.shares_material_with(s) && values.contains_key(key::PRESET) {
            notices.push(Notice::new(
                key::PRESET,
                NoticeCode::PresetShape,
                vec![
                    ("preset", Arg::text(p.id)),
                    ("preset_shape", Arg::text(p.shape.id())),
                    ("shape", Arg::text(s.id())),
                ],
            ));
        }
    }
    let base = chosen_preset.unwrap_or_else(|| default_preset_for(shape));
    let mut params = Params::from_preset(base);
    if let Some(s) = shape {
        params.shape = s;
    }

    // The rest in table order; the forces last, since their limit depends on all the others.
    let later = |s: &&Spec| s.key != key::SHAPE && s.key != key::PRESET;
    for s in PARAMS.iter().filter(later).filter(|s| !s.force) {
        if let Some(text) = values.get(s.key) {
            parse_value(s, text, None, &mut params, &mut notices);
        }
    }
    let asked = Asked {
        test: values.get(key::TEST).copied(),
        orient: values.get(key::ORIENT).copied(),
    };
    keep_elongated(&mut params, asked, &mut notices);
    keep_band_inside(&mut params, &mut notices);
    keep_tablet_in_batch(&mut params, &mut notices);
    keep_limits_ordered(&mut params, &mut notices);
    let limit = force_limit_n(&params);
    params.force_n = default_force_n(&params);
    for s in PARAMS.iter().filter(later).filter(|s| s.force) {
        if let Some(text) = values.get(s.key) {
            parse_value(s, text, Some(limit), &mut params, &mut notices);
        }
    }

    let chosen_preset = chosen_preset.filter(|p| params.matches_preset(p));
    // An explicit "custom" stays custom, even when the values are those of a preset.
    params.preset = match (chosen_preset, custom) {
        (Some(p), _) => Some(p.id),
        (None, true) => None,
        (None, false) => PRESETS
            .iter()
            .find(|p| params.matches_preset(p))
            .map(|p| p.id),
    };
    (params, notices)
}

/// Parses one row's text into `params`, or keeps its value with a notice. `max`: the upper
/// limit of a force row, in place of the row's own.
fn parse_value(
    s: &Spec,
    text: &str,
    max: Option<f64>,
    params: &mut Params,
    notices: &mut Vec<Notice>,
) {
    match s.kind {
        Kind::Number {
            min,
            max: row_max,
            integer,
            ..
        } => {
            let current = match s.get(params) {
                Value::Number(v) => v,
                _ => return,
            };
            let mut v = parse_number_in(s, text, current, min, max.unwrap_or(row_max), notices);
            if integer && v.fract() != 0.0 {
                let r = v.round();
                notices.push(Notice::new(
                    s.key,
                    NoticeCode::WholeNumber,
                    vec![
                        ("key", Arg::text(s.key)),
                        ("given", Arg::Typed { typed: v, unit: "" }),
                        ("used", Arg::Number(r)),
                    ],
                ));
                v = r;
            }
            s.set(params, Value::Number(v));
        }
        Kind::Choice(choices) => match choices.iter().find(|(id, _)| *id == text) {
            Some((id, _)) => s.set(params, Value::Choice(id)),
            None => notices.push(choice_notice(s.key, text, &s.text(params))),
        },
        Kind::Toggle => match parse_toggle(text) {
            Some(b) => s.set(params, Value::Toggle(b)),
            None => notices.push(Notice::new(
                s.key,
                NoticeCode::NotToggle,
                vec![
                    ("key", Arg::text(s.key)),
                    ("given", Arg::text(shorten(text))),
                    ("used", Arg::text(s.text(params))),
                ],
            )),
        },
    }
}

pub(super) fn parse_toggle(text: &str) -> Option<bool> {
    match text {
        "1" | "true" | "on" | "yes" => Some(true),
        "0" | "false" | "off" | "no" => Some(false),
        _ => None,
    }
}

/// Whether `text` is a value of the right kind for `spec` (in range or not).
fn well_formed(spec: &Spec, text: &str) -> bool {
    match spec.kind {
        Kind::Number { .. } => matches!(read_typed_number(text), Typed::Number(v) if v.is_finite()),
        Kind::Choice(choices) => choices.iter().any(|(id, _)| *id == text),
        Kind::Toggle => parse_toggle(text).is_some(),
    }
}

fn choice_notice(key: &str, given: &str, used: &str) -> Notice {
    let allowed: Vec<&str> = match spec(key).map(|s| s.kind) {
        Some(Kind::Choice(c)) => c.iter().map(|(id, _)| *id).collect(),
        _ => Vec::new(),
    };
    Notice::new(
        key,
        NoticeCode::NotChoice,
        vec![
            ("key", Arg::text(key)),
            ("given", Arg::text(shorten(given))),
            ("allowed", Arg::text(allowed.join(", "))),
            ("used", Arg::text(used)),
        ],
    )
}

/// Parses one number and clamps it to [min, max]; a malformed value gives `fallback`.
fn parse_number_in(
    s: &Spec,
    text: &str,
    fallback: f64,
    min: f64,
    max: f64,
    notices: &mut Vec<Notice>,
) -> f64 {
    let key = s.key;
    let with_unit = |number: f64| Arg::Quantity {
        number,
        unit: s.unit,
    };
    match read_typed_number(text) {
        Typed::Ambiguous { decimal, grouped } => {
            notices.push(Notice::new(
                key,
                NoticeCode::AmbiguousComma,
                vec![
                    ("key", Arg::text(key)),
                    ("given", Arg::text(shorten(text))),
                    (
                        "decimal",
                        Arg::Typed {
                            typed: decimal,
                            unit: "",
                        },
                    ),
                    (
                        "grouped",
                        Arg::Typed {
                            typed: grouped,
                            unit: "",
                        },
                    ),
                    ("used", with_unit(fallback)),
                ],
            ));
            fallback
        }
        Typed::Number(v) if v.is_finite() => {
            // -0 is 0 (a link writes it back as 0).
            let v = v + 0.0;
            let slack = |bound: f64| BOUND_SLACK * bound.abs().max(f64::MIN_POSITIVE);
            if v > max && v - max <= slack(max) {
                max
            } else if v < min && min - v <= slack(min) {
                min
            } else if v < min || v > max {
                let c = v.clamp(min, max);
                notices.push(Notice::new(
                    key,
                    NoticeCode::OutOfRange,
                    vec![
                        ("key", Arg::text(key)),
                        (
                            "given",
                            Arg::Typed {
                                typed: v,
                                unit: s.unit,
                            },
                        ),
                        ("min", with_unit(min)),
                        ("max", with_unit(max)),
                        ("used", with_unit(c)),
                    ],
                ));
                c
            } else {
                v
            }
        }
        _ => {
            notices.push(Notice::new(
                key,
                NoticeCode::NotNumber,
                vec![
                    ("key", Arg::text(key)),
                    ("given", Arg::text(shorten(text))),
                    ("used", with_unit(fallback)),
                ],
            ));
            fallback
        }
    }
}

/// The notice of a number typed with a comma that could be a decimal mark or a thousands
/// separator (`1,500`), `used` what is kept instead; `None` for any other text.
fn ambiguous_notice(s: &Spec, text: &str, used: Arg) -> Option<Notice> {
    let Typed::Ambiguous { decimal, grouped } = read_typed_number(text) else {
        return None;
    };
    let typed = |v: f64| Arg::Typed { typed: v, unit: "" };
    Some(Notice::new(
        s.key,
        NoticeCode::AmbiguousComma,
        vec![
            ("key", Arg::text(s.key)),
            ("given", Arg::text(shorten(text))),
            ("decimal", typed(decimal)),
            ("grouped", typed(grouped)),
            ("used", used),
        ],
    ))
}

/// Keeps echoed input short in messages (it is shown as text, never as HTML).
pub(super) fn shorten(s: &str) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == 40 {
            let _ = write!(out, "…");
            break;
        }
        out.push(c);
    }
    out
}

/// The keys that are on or off (the shell reads `1`, `true`, `on`, `yes` as on, as the parser
/// reads a toggle parameter).
const TOGGLES: [&str; 4] = ["embed", "explain", "contrast", "adv"];

/// The notices of a shell key's value the page reads other than as written (issue 31: a link's
/// `embed=maybe` was read as off without a word; an `origin=` entry that is no origin, or an
/// empty list, shut the message API for every page silently).
pub(super) fn check_shell_key(key: &str, value: &str) -> Vec<Notice> {
    let v = value.trim();
    let text = |s: &str| Arg::text(shorten(s));
    if TOGGLES.contains(&key) && parse_toggle(v).is_none() {
        let used = if key == "contrast" {
            "the system's"
        } else {
            "0"
        };
        return vec![Notice::new(
            key,
            NoticeCode::NotToggle,
            vec![
                ("key", Arg::text(key)),
                ("given", text(v)),
                ("used", Arg::text(used)),
            ],
        )];
    }
    if key != "origin" {
        return Vec::new();
    }
    let entries: Vec<&str> = v
        .split(',')
        .map(str::trim)
        .filter(|e| !e.is_empty())
        .collect();
    if entries.is_empty() {
        return vec![Notice::new("origin", NoticeCode::OriginEmpty, Vec::new())];
    }
    entries
        .into_iter()
        .filter(|e| *e != "*" && !is_origin(e))
        .take(4)
        .map(|e| {
            Notice::new(
                "origin",
                NoticeCode::OriginNotOrigin,
                vec![("given", text(e))],
            )
        })
        .collect()
}

/// `http(s)://host[:port]`, with nothing after the host but a `/`.
fn is_origin(entry: &str) -> bool {
    let Some(rest) = entry
        .strip_prefix("https://")
        .or_else(|| entry.strip_prefix("http://"))
    else {
        return false;
    };
    let host = rest.strip_suffix('/').unwrap_or(rest);
    !host.is_empty()
        && host
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-.:[]".contains(c))
}
