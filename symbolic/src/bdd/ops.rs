//! Operations that make new functions: connectives, quantification,
//! substitution and restriction.
//!
//! Every operation may fail with [`BddError::OutOfNodes`] (after one garbage
//! collection and retry), with [`BddError::ForeignHandle`] for an argument
//! made by another manager, and, except `not`, with [`BddError::Stopped`]
//! when the running check has reached a limit.

use super::{Bdd, BddError, BinOp, Manager, Substitution, VarSet};

/// [`BddError::Stopped`] when the check running on this thread has reached
/// its deadline, cancel flag or memory limit (`crate::check::budget`), so
/// that encoding, relation building and every fixpoint stop within a few
/// operations of it.
fn within_budget() -> Result<(), BddError> {
    match crate::check::budget::exceeded() {
        Some(limit) => Err(BddError::Stopped(limit)),
        None => Ok(()),
    }
}

impl Manager {
    /// `¬f`. (Constant time for OxiDD's complemented edges.)
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn not(&self, f: &Bdd) -> Result<Bdd, BddError> {
        self.engine().not(f)
    }

    /// `f ∧ g`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn and(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::And, f, g)
    }

    /// `f ∨ g`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn or(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::Or, f, g)
    }

    /// `f ⊕ g`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn xor(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::Xor, f, g)
    }

    /// `f ↔ g`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn iff(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::Iff, f, g)
    }

    /// `f → g`, that is `¬f ∨ g`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn imp(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::Imp, f, g)
    }

    /// `f ∧ ¬g`: set difference, in one pass.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn diff(&self, f: &Bdd, g: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().apply(BinOp::Diff, f, g)
    }

    /// `if f then g else h`, that is `(f ∧ g) ∨ (¬f ∧ h)`, in one pass.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn ite(&self, f: &Bdd, g: &Bdd, h: &Bdd) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().ite(f, g, h)
    }

    #[cfg(test)]
    /// The conjunction of all `fs`; ⊤ for none.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn and_all<'a>(
        &self,
        fs: impl IntoIterator<Item = &'a Bdd>,
    ) -> Result<Bdd, BddError> {
        fs.into_iter()
            .try_fold(self.tt(), |acc, f| self.and(&acc, f))
    }

    #[cfg(test)]
    /// The disjunction of all `fs`; ⊥ for none.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn or_all<'a>(
        &self,
        fs: impl IntoIterator<Item = &'a Bdd>,
    ) -> Result<Bdd, BddError> {
        fs.into_iter()
            .try_fold(self.ff(), |acc, f| self.or(&acc, f))
    }

    /// `∃ vars. f`: true on an assignment iff some values of `vars` make `f`
    /// true; the result does not depend on `vars`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn exists(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().exists(f, vars)
    }

    #[cfg(test)]
    /// `∀ vars. f`: true on an assignment iff all values of `vars` make `f`
    /// true; the result does not depend on `vars`.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn forall(&self, f: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        self.engine().forall(f, vars)
    }

    /// The relational product `∃ vars. f ∧ g`, fused into one pass so that the
    /// conjunction is never built whole (OxiDD's `apply_exists`).
    ///
    /// This is the image operator: with `t` a transition relation over
    /// current and next copies and `s` a set over the current ones,
    /// `and_exists(s, t, current)` is the set of successors, over the next
    /// copies.
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn and_exists(&self, f: &Bdd, g: &Bdd, vars: &VarSet) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().and_exists(f, g, vars)
    }

    /// `f[v₁ ↦ r₁, …, vₖ ↦ rₖ]`: every replaced variable at once, each `rᵢ`
    /// read over the original variables (so `x ↦ y, y ↦ x` swaps).
    ///
    /// # Errors
    ///
    /// See [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn substitute(&self, f: &Bdd, subst: &Substitution) -> Result<Bdd, BddError> {
        within_budget()?;
        self.engine().substitute(f, &subst.0)
    }

    /// `f[from₁ ↦ x_to₁, …]`, simultaneously: the renaming that moves a set
    /// between the current and the next copies of the state variables.
    ///
    /// The [`Substitution`] for `pairs` is made on first use and remembered
    /// (for a few dozen distinct `pairs`), so calling this with the same
    /// pairs over and over reuses the apply cache like a prepared
    /// [`Manager::renaming`] would, at the price of hashing `pairs` per call.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], [`BddError::DuplicateSubstitution`], and
    /// see [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn rename(&self, f: &Bdd, pairs: &[(u32, u32)]) -> Result<Bdd, BddError> {
        let subst = self.remembered_renaming(pairs)?;
        self.substitute(f, &subst)
    }

    #[cfg(test)]
    /// The cofactor of `f` by a partial assignment: `f` with each variable of
    /// `assignment` fixed to its value (later pairs for a variable override
    /// earlier ones). The result does not depend on those variables.
    ///
    /// # Errors
    ///
    /// [`BddError::VarOutOfRange`], and see [the conventions](crate::bdd#errors-and-limits).
    pub(crate) fn restrict(&self, f: &Bdd, assignment: &[(u32, bool)]) -> Result<Bdd, BddError> {
        let lits = self.sorted_literals(assignment)?;
        self.engine().restrict(f, &lits)
    }
}
