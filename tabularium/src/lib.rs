//! Tabularium: tabula records and legions of tabulae
