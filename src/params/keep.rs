//! The kept batch of the breaking-force test (issue 23): the link key `keep=` holds the
//! share-link query that makes a batch (its material, tablet, test, strength, Weibull modulus,
//! seed and size), so a lecturer can keep one batch beside the next. The batch is recomputed from
//! these parameters, never stored as numbers: the same text gives the same batch.
//!
//! Untrusted like any link: a text that does not parse without a notice, or that holds no batch
//! of the diametral test, is refused with one notice, and no batch is kept (the safe value).

use super::key;
use super::parse::shorten;
use super::query::parse_query;
use super::row::{Effect, Spec};
use super::shell_keys::KEEP_KEY;
use super::{Notice, Params};
use crate::text::{Arg, NoticeCode};

/// Whether a row makes the batch: every row but the force (F, and Play's unloading force), the
/// camera and the tablet under the platens, which only say where the crush is now.
fn makes_batch(s: &Spec) -> bool {
    !s.force && s.effect != Effect::View && s.key != key::TABLET
}

/// The text of `keep=` for the batch of `params`: its canonical query without the rows that do
/// not make the batch. `parse_keep` of it gives the same batch.
pub fn kept_query(params: &Params) -> String {
    params.to_query_of(makes_batch)
}

/// The params of a kept batch's text, or the notice that says why none is kept: the text must
/// parse without a notice (no unknown key, no value out of range) and hold a batch (`batch` > 0)
/// of the diametral test.
pub fn parse_keep(text: &str) -> Result<Params, Notice> {
    let (params, notices) = parse_query(text);
    if let Some(first) = notices.first() {
        return Err(Notice::new(
            KEEP_KEY,
            NoticeCode::KeepMalformed,
            vec![
                ("given", Arg::text(shorten(text))),
                ("key", Arg::text(first.key.clone())),
            ],
        ));
    }
    if !params.is_diametral() || params.batch == 0 {
        return Err(no_batch_notice(text));
    }
    Ok(params)
}

/// The notice of a kept text that holds no batch (also when the strength formulas refuse its
/// parameters: [`crate::model::batch_of`] is `None`).
pub fn no_batch_notice(text: &str) -> Notice {
    Notice::new(
        KEEP_KEY,
        NoticeCode::KeepNoBatch,
        vec![("given", Arg::text(shorten(text)))],
    )
}
