//! [`Store::put_import`]: an import's records, the membership of the legion it fills and its
//! header, written as one transaction (an import is visible whole or not at all).

use std::collections::{BTreeMap, BTreeSet};

use redb::ReadableTable;

use super::{HEADERS, LATEST, LegionOutcome, MEMBERS, RECORDS, Store, StoreError, put_in};
use crate::record::Record;

impl Store {
    /// Stores `records` (each through the `put` rule), makes the records of legion `legion` its
    /// membership (replacing the previous one) and `header` its header, and adds the records of other
    /// legions (e.g. the image catalogue, shared by many imports) to their legions' membership without
    /// removing anything. One transaction, committed only when something changed.
    pub fn put_import(
        &self,
        legion: &str,
        header: &str,
        records: &[Record],
    ) -> Result<LegionOutcome, StoreError> {
        let mut members: BTreeMap<&str, BTreeSet<u64>> = BTreeMap::new();
        members.entry(legion).or_default();
        for r in records {
            members
                .entry(r.legion.as_str())
                .or_default()
                .insert(r.serial.0);
        }
        let txn = self.write_txn()?;
        let mut outcome = LegionOutcome::default();
        {
            let mut recs = txn.open_table(RECORDS)?;
            let mut latest = txn.open_table(LATEST)?;
            for r in records {
                let o = put_in(&mut recs, &mut latest, r)?;
                if o.created {
                    outcome.created.push((o.serial, o.version));
                } else {
                    outcome.unchanged += 1;
                }
            }
            let mut mt = txn.open_table(MEMBERS)?;
            for (l, wanted) in &members {
                let mut stored: BTreeSet<u64> = BTreeSet::new();
                for e in mt.range((*l, 0u64)..=(*l, u64::MAX))? {
                    stored.insert(e?.0.value().1);
                }
                if *l == legion {
                    for s in stored.difference(wanted) {
                        mt.remove((*l, *s))?;
                        outcome.legion_changed = true;
                    }
                }
                for s in wanted.difference(&stored) {
                    mt.insert((*l, *s), ())?;
                    outcome.legion_changed = true;
                }
            }
            let mut ht = txn.open_table(HEADERS)?;
            let same_header = ht.get(legion)?.is_some_and(|h| h.value() == header);
            if !same_header {
                ht.insert(legion, header)?;
                outcome.legion_changed = true;
            }
        }
        if outcome.is_noop() {
            txn.abort()?;
        } else {
            txn.commit()?;
        }
        Ok(outcome)
    }
}
