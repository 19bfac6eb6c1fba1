//! The exercise player's own sentences (www/exercise.js): their one English home, by id, with
//! `{name}`s the player fills (www/i18n.js `t`). The player gets them from its wasm
//! (`exerciseTexts`); the other languages are `www/i18n/exercise/<lang>.json`, keyed by the same
//! ids and loaded as the page loads its catalogue (`tests/i18n.rs` fails on a missing id or
//! placeholder). Apart from the page's catalogue: the lab's page does not load them.

/// `(id, English)`: the feedback, the score, the gradebook line and the file's refusals.
pub const PLAYER_TEXTS: &[(&str, &str)] = &[
    ("exercise.check", "Check"),
    ("exercise.right", "Right."),
    ("exercise.wrong", "Not yet."),
    (
        "exercise.reached",
        "Reached: the lab is within the tolerance.",
    ),
    (
        "exercise.not_reached",
        "Not reached yet: set the lab and check again.",
    ),
    ("exercise.not_number", "\"{typed}\" is not a number."),
    (
        "exercise.score",
        "Score: {score} of {max} points ({pass} % to pass).",
    ),
    ("exercise.passed", "Passed."),
    ("exercise.hint", "Hint"),
    (
        "exercise.recording",
        "Your score is being recorded (SCORM {version}).",
    ),
    (
        "exercise.not_recording",
        "Not opened from a learning management system: your score is not being recorded.",
    ),
    (
        "exercise.no_file",
        "No exercise file: open this page with ?x=<exercise file>.",
    ),
    (
        "exercise.refused",
        "Refused: the exercise file {url} is on {origin}, which this player does not list. Only files from this site (or the origins its configuration lists) are loaded.",
    ),
    (
        "exercise.failed",
        "The exercise file {url} could not be read: {error}",
    ),
    ("exercise.invalid", "This exercise file has mistakes:"),
    ("exercise.lab_failed", "The lab did not start: {error}"),
    (
        "exercise.attempts_left",
        "{left} of {allowed} checks left.",
    ),
    ("exercise.no_attempts", "No checks left."),
    (
        "exercise.not_bound",
        "Refused: this package plays its own exercise only, not {url}.",
    ),
    (
        "exercise.lms_refused",
        "The gradebook did not take your result ({element}: error {code}, {message}): it is not recorded.",
    ),
    (
        "exercise.refused_locked",
        "Not graded: the lab's {label} is no longer the exercise's. Reload the exercise, then check again.",
    ),
    (
        "exercise.refused_setting",
        "Not graded: this task is done with {label}: {expected}. Set the lab back and check again.",
    ),
];
