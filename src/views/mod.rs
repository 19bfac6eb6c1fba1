//! Views of the state and the tables for the page, built natively with the catalogue passed in.

pub mod applies;
