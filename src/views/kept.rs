//! A kept batch as the page reads it (`Lab.kept(text)`, issue 23): the batch recomputed from the
//! text of `keep=` ([`crate::params::parse_keep`]), what it is (its material, in the catalogue's
//! language), its size and seed; or, for a text that holds no batch, the notice that says why
//! and no batch.

use serde::Serialize;

use super::applies::{material, Text};
use super::hide::Hide;
use super::state::{BatchView, NoticeView};
use crate::i18n::Catalogue;
use crate::model::batch_of;
use crate::params::{kept_query, no_batch_notice, parse_keep};

/// `{ query, material, seed, batch, notices }`: `query` is the canonical text of `keep=`;
/// everything but `notices` is `null` when no batch is kept. As a page that hides `hide` reads
/// it: the batch's hidden columns `null`, a custom material's E `?` where a parameter is hidden.
#[derive(Serialize)]
pub struct KeptView<'h> {
    pub query: Option<String>,
    pub material: Option<Text>,
    pub seed: Option<u64>,
    pub batch: Option<BatchView<'h>>,
    pub notices: Vec<NoticeView>,
}

impl<'h> KeptView<'h> {
    /// The kept batch of the text of `keep=`, as a page that hides `hide` reads it.
    pub fn new(text: &str, catalogue: &Catalogue, hide: &'h Hide) -> KeptView<'h> {
        let none = |notices| KeptView {
            query: None,
            material: None,
            seed: None,
            batch: None,
            notices,
        };
        let params = match parse_keep(text) {
            Ok(params) => params,
            Err(notice) => return none(vec![NoticeView::from(&notice)]),
        };
        match batch_of(&params) {
            Some(batch) => {
                let mut material = material(&params, catalogue);
                hide.mask_material(&mut material);
                KeptView {
                    query: Some(kept_query(&params)),
                    material: Some(material),
                    seed: Some(params.seed),
                    batch: Some(BatchView(batch, params.specification(), hide)),
                    notices: Vec::new(),
                }
            }
            // Parameters the strength formulas refuse: no batch, as for the state's own.
            None => none(vec![NoticeView::from(&no_batch_notice(text))]),
        }
    }
}
