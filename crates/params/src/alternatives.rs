//! Declared alternative forms of a model's parameters.

/// Parameters a model takes in one of several forms, declared in its
/// registry entry: e.g. a torsion spring given by `r`, `lambda` or
/// `stiffness`, or a drift-flux model given by `c0` with `v_gj` or by a
/// `closure`.
///
/// The model's builder checks the combination (with a message that states
/// each form's range); the facade uses the declaration to keep a case
/// consistent: overriding a key of one form removes the keys of the other
/// forms from the same table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Alternatives {
    /// The forms; each is the set of keys given together.
    pub forms: &'static [&'static [&'static str]],
    /// Whether one form must be given (`false`: none is also valid).
    pub required: bool,
}

impl Alternatives {
    /// The form `key` belongs to, if any.
    pub fn form_of(&self, key: &str) -> Option<&'static [&'static str]> {
        self.forms.iter().copied().find(|f| f.contains(&key))
    }

    /// The keys of the other forms than `key`'s: the ones to drop when
    /// `key` is set. Empty if `key` is not in any form.
    pub fn rivals_of(&self, key: &str) -> Vec<&'static str> {
        match self.form_of(key) {
            None => Vec::new(),
            Some(own) => self
                .forms
                .iter()
                .flat_map(|f| f.iter().copied())
                .filter(|k| !own.contains(k))
                .collect(),
        }
    }
}

/// The keys to drop from a table when `key` is set, over all of a model's
/// [`Alternatives`].
pub fn rivals(alternatives: &[Alternatives], key: &str) -> Vec<&'static str> {
    alternatives.iter().flat_map(|a| a.rivals_of(key)).collect()
}
