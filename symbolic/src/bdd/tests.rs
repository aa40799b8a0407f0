//! Limits and errors; the truth-table oracle is `oracle_tests.rs`.

use super::*;

fn options(backend: Backend) -> BddOptions {
    BddOptions::small().with_backend(backend)
}

/// `⋀ᵢ xᵢ ↔ x_{i+k}` over `2k` variables in the order `x₀ … x_{2k-1}`: the
/// textbook function whose diagram is exponential in `k` under this order.
fn bad_order_equality(m: &Manager, k: u32) -> Result<Bdd, BddError> {
    let mut f = m.tt();
    for i in 0..k {
        let eq = m.iff(&m.var(i)?, &m.var(i + k)?)?;
        f = m.and(&f, &eq)?;
    }
    Ok(f)
}

#[test]
fn a_tiny_node_budget_is_an_error_not_a_panic() {
    for backend in Backend::compiled_in() {
        let m = Manager::new(24, &options(backend).with_node_capacity(200)).unwrap();
        assert_eq!(m.node_capacity(), 200);
        let err = bad_order_equality(&m, 12).unwrap_err();
        assert_eq!(err, BddError::OutOfNodes { limit: 200 }, "{backend}");
        assert!(err.to_string().contains("200"));
        // The manager is still usable for what fits.
        let small = bad_order_equality(&m, 3).unwrap();
        let all = m.all_vars().unwrap();
        assert_eq!(
            m.sat_count(&small, &all).unwrap(),
            BigUint::from(1u32 << 21)
        );
    }
}

#[test]
fn a_budget_below_the_variable_count_fails_at_creation() {
    let err = Manager::new(100, &BddOptions::small().with_node_capacity(50)).unwrap_err();
    assert_eq!(err, BddError::OutOfNodes { limit: 50 });
}

#[test]
fn dead_nodes_do_not_count_against_the_budget() {
    // Each round builds and drops a diagram of a few hundred nodes; together
    // they exceed the budget many times over, and collection (in the
    // background, or the retry's) must keep up.
    let m = Manager::new(20, &BddOptions::small().with_node_capacity(2_000)).unwrap();
    let all = m.all_vars().unwrap();
    let mut inner_product = m.ff();
    for i in 0..7 {
        let a = m.var(i).unwrap();
        let b = m.var(i + 10).unwrap();
        inner_product = m.xor(&inner_product, &m.and(&a, &b).unwrap()).unwrap();
    }
    for round in 0..256u32 {
        // A different function each round, so that no node is revived.
        let lits: Vec<(u32, bool)> = (0..8).map(|v| (2 * v, round >> v & 1 == 1)).collect();
        let cube = m.cube(&lits).unwrap();
        let f = m.xor(&inner_product, &cube).unwrap();
        let count = m.sat_count(&f, &all).unwrap();
        assert!(count > BigUint::from(0u32), "round {round}");
    }
    assert!(m.gc_count().unwrap() > 0, "collections ran");
    m.collect_garbage();
    assert!(m.live_nodes().unwrap() < 2_000);
}

#[test]
fn deep_managers_do_not_overflow_a_small_stack() {
    // 40,000 levels: far more than a 256 KiB stack could recurse over.
    const N: u32 = 40_000;
    let work = || -> Result<(), BddError> {
        let m = Manager::new(N, &BddOptions::small())?;
        let even: Vec<(u32, bool)> = (0..N).step_by(2).map(|v| (v, true)).collect();
        let odd: Vec<(u32, bool)> = (1..N).step_by(2).map(|v| (v, false)).collect();
        let a = m.cube(&even)?;
        let b = m.cube(&odd)?;
        let c = m.or(&a, &b)?;
        let d = m.xor(&c, &a)?;
        assert_eq!(d, m.diff(&b, &a)?);
        let pairs: Vec<(u32, u32)> = (0..N / 2).map(|i| (2 * i, 2 * i + 1)).collect();
        let e = m.rename(&a, &pairs)?;
        assert_eq!(e.node_count(), a.node_count());
        let evens = m.var_set(&(0..N).step_by(2).collect::<Vec<_>>())?;
        assert!(m.and_exists(&c, &d, &evens)?.node_count() > N as usize / 2);
        // |a| = |b| = 2^(N/2), and a ∧ b is the one assignment 1010…10.
        let expected = (BigUint::from(1u32) << (N / 2 + 1)) - 1u32;
        assert_eq!(m.sat_count(&c, &m.all_vars()?)?, expected);
        Ok(())
    };
    let joined = std::thread::Builder::new()
        .stack_size(256 * 1024)
        .spawn(work)
        .unwrap()
        .join();
    joined.unwrap().unwrap();
}

#[test]
fn variables_are_checked() {
    for backend in Backend::compiled_in() {
        let m = Manager::new(4, &options(backend)).unwrap();
        let out = BddError::VarOutOfRange {
            var: 4,
            num_vars: 4,
        };
        assert_eq!(m.var(4).unwrap_err(), out);
        assert_eq!(m.nvar(4).unwrap_err(), out);
        assert_eq!(m.var_set(&[0, 4]).unwrap_err(), out);
        assert_eq!(m.cube(&[(4, true)]).unwrap_err(), out);
        assert_eq!(m.renaming(&[(0, 4)]).unwrap_err(), out);
        assert_eq!(m.renaming(&[(4, 0)]).unwrap_err(), out);
        let x = m.var(0).unwrap();
        assert_eq!(m.restrict(&x, &[(4, true)]).unwrap_err(), out);
        assert_eq!(
            m.renaming(&[(1, 0), (1, 2)]).unwrap_err(),
            BddError::DuplicateSubstitution { var: 1 }
        );
        assert_eq!(
            m.substitution(&[(2, x.clone()), (2, x.clone())])
                .unwrap_err(),
            BddError::DuplicateSubstitution { var: 2 }
        );
    }
}

#[test]
fn options_are_checked() {
    let err = Manager::new(
        4,
        &BddOptions::small().with_cache_capacity(BddOptions::MAX_CACHE_CAPACITY + 1),
    )
    .unwrap_err();
    assert!(matches!(
        err,
        BddError::InvalidOption {
            option: "cache_capacity",
            ..
        }
    ));
    let err = Manager::new(oxidd_backend::MAX_VARS + 1, &BddOptions::small()).unwrap_err();
    assert!(matches!(
        err,
        BddError::TooManyVars {
            backend: Backend::Oxidd,
            ..
        }
    ));
    // Threads: 0 means one.
    let m = Manager::new(2, &BddOptions::small().with_threads(0)).unwrap();
    assert!(m.and(&m.var(0).unwrap(), &m.var(1).unwrap()).is_ok());
}

#[cfg(not(feature = "biodivine"))]
#[test]
fn a_backend_not_compiled_in_is_an_error() {
    assert!(!Backend::Biodivine.is_compiled_in());
    let err = Manager::new(2, &options(Backend::Biodivine)).unwrap_err();
    assert_eq!(
        err,
        BddError::BackendNotCompiled {
            backend: Backend::Biodivine,
            feature: "biodivine"
        }
    );
    assert!(err.to_string().contains("`biodivine`"));
}

#[cfg(feature = "biodivine")]
#[test]
fn biodivine_is_limited_to_u16_variables() {
    assert!(Backend::Biodivine.is_compiled_in());
    let err = Manager::new(70_000, &options(Backend::Biodivine)).unwrap_err();
    assert!(matches!(
        err,
        BddError::TooManyVars {
            backend: Backend::Biodivine,
            ..
        }
    ));
}

#[test]
fn handles_of_another_manager_are_refused() {
    let managers: Vec<Manager> = Backend::compiled_in()
        .flat_map(|b| [Manager::new(3, &options(b)), Manager::new(4, &options(b))])
        .map(Result::unwrap)
        .collect();
    for m in &managers {
        for other in managers.iter().filter(|o| !std::ptr::eq(*o, m)) {
            let foreign = other.var(0).unwrap();
            let foreign_set = other.var_set(&[0]).unwrap();
            let foreign_subst = other.renaming(&[(0, 1)]).unwrap();
            let x = m.var(1).unwrap();
            let set = m.var_set(&[0]).unwrap();
            let e = BddError::ForeignHandle;
            assert_eq!(m.not(&foreign).unwrap_err(), e);
            assert_eq!(m.and(&x, &foreign).unwrap_err(), e);
            assert_eq!(m.ite(&x, &x, &foreign).unwrap_err(), e);
            assert_eq!(m.exists(&foreign, &set).unwrap_err(), e);
            assert_eq!(m.exists(&x, &foreign_set).unwrap_err(), e);
            assert_eq!(m.and_exists(&x, &x, &foreign_set).unwrap_err(), e);
            assert_eq!(m.substitute(&x, &foreign_subst).unwrap_err(), e);
            assert_eq!(m.substitution(&[(0, foreign.clone())]).unwrap_err(), e);
            assert_eq!(m.sat_count(&foreign, &set).unwrap_err(), e);
            assert_eq!(m.eval(&foreign, |_| true).unwrap_err(), e);
        }
    }
}

#[test]
fn rename_remembers_its_renamings() {
    let m = Manager::new(4, &BddOptions::small()).unwrap();
    let f = m.and(&m.var(0).unwrap(), &m.var(2).unwrap()).unwrap();
    let pairs = [(0, 1), (2, 3)];
    let once = m.rename(&f, &pairs).unwrap();
    let twice = m.rename(&f, &pairs).unwrap();
    assert_eq!(once, twice);
    assert_eq!(m.renamings.lock().unwrap().len(), 1);
    // More distinct renamings than are remembered.
    for from in 0..4u32 {
        for to in 0..4u32 {
            for from2 in 0..4u32 {
                for to2 in 0..4u32 {
                    if from != from2 {
                        m.rename(&f, &[(from, to), (from2, to2)]).unwrap();
                    }
                }
            }
        }
    }
    assert!(m.renamings.lock().unwrap().len() <= build::RENAMING_MEMORY);
}

#[test]
fn a_manager_without_variables_has_two_functions() {
    for backend in Backend::compiled_in() {
        let m = Manager::new(0, &options(backend)).unwrap();
        let none = m.var_set(&[]).unwrap();
        assert_eq!(m.sat_count(&m.tt(), &none).unwrap(), BigUint::from(1u32));
        assert_eq!(m.sat_count(&m.ff(), &none).unwrap(), BigUint::from(0u32));
        assert_eq!(m.pick_one(&m.tt(), &none).unwrap(), Some(vec![]));
        assert_eq!(m.pick_one(&m.ff(), &none).unwrap(), None);
        assert_eq!(m.exists(&m.tt(), &none).unwrap(), m.tt());
        assert!(m.eval(&m.tt(), |_| false).unwrap());
        assert_eq!(
            m.var(0).unwrap_err(),
            BddError::VarOutOfRange {
                var: 0,
                num_vars: 0
            }
        );
    }
}

#[test]
fn constants_literals_and_debug() {
    for backend in Backend::compiled_in() {
        let m = Manager::new(2, &options(backend)).unwrap();
        assert!(m.tt().is_true() && !m.tt().is_false());
        assert!(m.ff().is_false() && !m.ff().is_true());
        assert_eq!(m.constant(true), m.tt());
        assert_eq!(m.literal(1, false).unwrap(), m.nvar(1).unwrap());
        assert_eq!(m.not(&m.var(0).unwrap()).unwrap(), m.nvar(0).unwrap());
        assert_eq!(m.and_all([]).unwrap(), m.tt());
        assert_eq!(m.or_all([]).unwrap(), m.ff());
        assert_eq!(format!("{:?}", m.tt()), "Bdd(⊤)");
        assert!(format!("{:?}", m.var(0).unwrap()).contains("nodes"));
        assert_eq!(m.backend(), backend);
        assert_eq!(m.var(0).unwrap().backend(), backend);
        let s = m.var_set(&[1, 0, 1]).unwrap();
        assert_eq!(s.vars(), &[0, 1]);
        assert!(s.contains(1) && !s.is_empty() && s.len() == 2);
        let r = m.renaming(&[(1, 0)]).unwrap();
        assert_eq!(r.as_renaming(), Some(&[(1, 0)][..]));
        assert_eq!(r.vars().collect::<Vec<_>>(), vec![1]);
        assert_eq!(r.replacement(1), Some(&m.var(0).unwrap()));
        assert_eq!(r.replacement(0), None);
    }
}

#[test]
fn the_public_types_can_cross_threads() {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<Manager>();
    send_sync::<Bdd>();
    send_sync::<VarSet>();
    send_sync::<Substitution>();
    send_sync::<BddError>();
}

/// A function of the even (current) variables of `2 * bits` interleaved
/// ones: a disjunction of `cubes` pseudo-random cubes.
fn some_current_set(m: &Manager, bits: u32, cubes: u32, seed: u64) -> Bdd {
    let mut state = seed;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as u32
    };
    let mut f = m.ff();
    for _ in 0..cubes {
        let lits: Vec<(u32, bool)> = (0..bits)
            .filter_map(|i| match next() % 3 {
                0 => None,
                k => Some((2 * i, k == 2)),
            })
            .collect();
        f = m.or(&f, &m.cube(&lits).unwrap()).unwrap();
    }
    f
}

#[test]
fn renaming_agrees_with_substitution_by_literals() {
    // biodivine renames order-keeping renamings by relabelling its array and
    // the others by composition; OxiDD substitutes either way.
    const BITS: u32 = 12;
    for backend in Backend::compiled_in() {
        let m = Manager::new(2 * BITS, &options(backend)).unwrap();
        let to_next: Vec<(u32, u32)> = (0..BITS).map(|i| (2 * i, 2 * i + 1)).collect();
        let to_current: Vec<(u32, u32)> = (0..BITS).map(|i| (2 * i + 1, 2 * i)).collect();
        // The same renaming as a substitution by literals (not marked as a
        // renaming, so never relabelled).
        let general = m
            .substitution(
                &to_next
                    .iter()
                    .map(|&(from, to)| (from, m.var(to).unwrap()))
                    .collect::<Vec<_>>(),
            )
            .unwrap();
        assert!(general.as_renaming().is_none());
        // Reversing the current bits does not keep the order.
        let reverse: Vec<(u32, u32)> = (0..BITS).map(|i| (2 * i, 2 * (BITS - 1 - i))).collect();
        for seed in 0..20 {
            let f = some_current_set(&m, BITS, 30, seed);
            let fast = m.rename(&f, &to_next).unwrap();
            assert_eq!(
                fast,
                m.substitute(&f, &general).unwrap(),
                "{backend} seed {seed}"
            );
            assert_eq!(fast.node_count(), f.node_count());
            assert_eq!(m.rename(&fast, &to_current).unwrap(), f);
            let reversed = m.rename(&f, &reverse).unwrap();
            assert_eq!(m.rename(&reversed, &reverse).unwrap(), f);
        }
    }
}

#[test]
fn renaming_out_of_nodes_is_an_error() {
    const BITS: u32 = 12;
    for backend in Backend::compiled_in() {
        let probe = Manager::new(2 * BITS, &options(backend)).unwrap();
        let size = some_current_set(&probe, BITS, 30, 7).node_count();
        // Room for the literals, `f` and a little, not for `f`'s renamed copy.
        let budget = 2 * BITS as usize + size + size / 2;
        let m = Manager::new(2 * BITS, &options(backend).with_node_capacity(budget)).unwrap();
        let f = some_current_set(&m, BITS, 30, 7);
        let to_next: Vec<(u32, u32)> = (0..BITS).map(|i| (2 * i, 2 * i + 1)).collect();
        if backend == Backend::Oxidd {
            assert_eq!(
                m.rename(&f, &to_next).unwrap_err(),
                BddError::OutOfNodes { limit: budget },
                "{backend}"
            );
        } else {
            // biodivine bounds each result, not the total.
            assert!(m.rename(&f, &to_next).is_ok());
        }
    }
}

/// The example of the module docs.
#[test]
fn module_example() -> Result<(), BddError> {
    // Two state bits, current (0, 2) and next (1, 3) interleaved.
    let m = Manager::new(4, &BddOptions::small())?;
    let (x0, x0n, x1, x1n) = (m.var(0)?, m.var(1)?, m.var(2)?, m.var(3)?);
    // The transition relation of "x1' = x0, x0' = ¬x1" (a 2-bit twisted ring).
    let t = m.and(&m.iff(&x1n, &x0)?, &m.iff(&x0n, &m.not(&x1)?)?)?;
    let current = m.var_set(&[0, 2])?;
    let init = m.and(&m.not(&x0)?, &m.not(&x1)?)?; // 00
                                                   // Post-image: ∃ current. init ∧ t, then rename next → current.
    let image = m.and_exists(&init, &t, &current)?;
    let post = m.rename(&image, &[(1, 0), (3, 2)])?;
    assert_eq!(post, m.and(&x0, &m.not(&x1)?)?); // 00 → 10
    assert_eq!(m.sat_count(&post, &current)?, 1u32.into());
    assert_eq!(
        m.pick_one(&post, &current)?,
        Some(vec![(0, true), (2, false)])
    );
    Ok(())
}

#[test]
fn worker_threads_that_cannot_start_are_an_error_not_a_panic() {
    use super::oxidd_backend::startable_threads_with;
    assert_eq!(startable_threads_with(2, 1 << 16), Ok(2));
    assert_eq!(startable_threads_with(1, 1 << 16), Ok(1));
    // No system gives a thread a stack of half the address space.
    let err = startable_threads_with(4, usize::MAX / 2).unwrap_err();
    assert!(matches!(err, BddError::NoWorkerThread(_)), "{err}");
}

#[test]
fn tidy_collects_once_the_table_has_grown() {
    let m = Manager::new(40, &BddOptions::small()).unwrap();
    // Below the floor nothing is collected.
    let before = m.gc_count();
    m.tidy();
    assert_eq!(m.gc_count(), before);
    let set = some_current_set(&m, 20, 64, 7);
    drop(set);
    m.tidy_above.store(0, std::sync::atomic::Ordering::Relaxed);
    m.tidy();
    assert!(m.gc_count() > before, "a table above its mark is collected");
    let mark = m.tidy_above.load(std::sync::atomic::Ordering::Relaxed);
    assert!(mark >= build::TIDY_FLOOR);
}
