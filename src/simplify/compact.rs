//! Order-keeping compaction without a branch on each answer.

/// Moves the items `keep` accepts to the front of `list`, in their order, and returns how many
/// there are (the caller truncates). Which items stay (live triangles of a fan, current queue
/// entries) is as good as random, so each is written and the count moves only for those
/// kept: no branch on the answer to mispredict.
#[inline]
pub(super) fn compact<T: Copy>(list: &mut [T], mut keep: impl FnMut(&T) -> bool) -> usize {
    let mut kept = 0;
    for i in 0..list.len() {
        let x = list[i];
        list[kept] = x;
        kept += keep(&x) as usize;
    }
    kept
}
