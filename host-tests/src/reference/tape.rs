//! Evaluation order of an expression graph computed once per root set, so
//! the reference does not sort the graph at every evaluation.
//!
//! Node semantics come from [`codegen::problem::interp::apply`] (the
//! interpreter's arithmetic); leaves and parameter-array loops are read
//! here.

use std::collections::HashMap;

const NONE: u32 = u32::MAX;

use codegen::problem::dag::{Dag, Elem, Leaf, NodeId, Op};
use codegen::problem::interp::{Scalar, apply};

/// The values a tape reads.
pub struct Inputs<'a, S> {
    /// States.
    pub x: &'a [S],
    /// Controls.
    pub u: &'a [S],
    /// Dilation.
    pub s: &'a S,
    /// Parameter values, flat per parameter.
    pub params: &'a [Vec<f64>],
    /// Element size of each parameter.
    pub elem_sizes: &'a [usize],
    /// Loop index.
    pub index: usize,
}

/// A topologically ordered list of the nodes that `roots` depend on
/// (summands of loops excluded: they have their own tapes).
#[derive(Clone, Debug)]
pub struct Tape {
    order: Vec<NodeId>,
    // position in `order` of each graph node (NONE when absent)
    slot: Vec<u32>,
    roots: Vec<NodeId>,
    loops: HashMap<u32, Tape>,
}

impl Tape {
    /// The tape of `roots`.
    pub fn new(dag: &Dag, roots: &[NodeId]) -> Self {
        let order = dag.topo_outside_loops(roots);
        let mut slot = vec![NONE; dag.len()];
        for (t, id) in order.iter().enumerate() {
            if let Some(e) = slot.get_mut(id.0 as usize) {
                *e = u32::try_from(t).unwrap_or(NONE);
            }
        }
        let mut loops = HashMap::new();
        for id in &order {
            if let Op::LoopSum(term, _) = dag.get(*id) {
                loops.entry(id.0).or_insert_with(|| Tape::new(dag, &[term]));
            }
        }
        Tape {
            order,
            slot,
            roots: roots.to_vec(),
            loops,
        }
    }

    /// Values of the roots.
    pub fn eval<S: Scalar>(&self, dag: &Dag, inp: &Inputs<'_, S>) -> Vec<S> {
        let nan = S::from_f64(f64::NAN);
        let mut vals: Vec<S> = Vec::with_capacity(self.order.len());
        for id in &self.order {
            let op = dag.get(*id);
            let v = match op {
                Op::Leaf(Leaf::State(k)) => inp.x.get(k as usize).cloned().unwrap_or(nan.clone()),
                Op::Leaf(Leaf::Control(k)) => inp.u.get(k as usize).cloned().unwrap_or(nan.clone()),
                Op::Leaf(Leaf::Dilation) => inp.s.clone(),
                Op::Leaf(Leaf::Param {
                    param,
                    elem,
                    offset,
                }) => {
                    let size = inp.elem_sizes.get(param as usize).copied().unwrap_or(0);
                    let e = match elem {
                        Elem::Whole => 0,
                        Elem::Fixed(k) => k as usize,
                        Elem::Loop => inp.index,
                    };
                    S::from_f64(
                        inp.params
                            .get(param as usize)
                            .and_then(|p| p.get(e * size + offset as usize))
                            .copied()
                            .unwrap_or(f64::NAN),
                    )
                }
                Op::LoopSum(_, count) => {
                    let mut acc = S::from_f64(0.0);
                    if let Some(t) = self.loops.get(&id.0) {
                        for i in 0..count as usize {
                            let sub = Inputs { index: i, ..*inp };
                            if let Some(v) = t.eval(dag, &sub).into_iter().next() {
                                acc = acc + v;
                            }
                        }
                    }
                    acc
                }
                _ => apply(&op, |a| self.value(&vals, a).unwrap_or(nan.clone())),
            };
            vals.push(v);
        }
        self.roots
            .iter()
            .map(|&r| self.value(&vals, r).unwrap_or(nan.clone()))
            .collect()
    }

    fn value<S: Clone>(&self, vals: &[S], id: NodeId) -> Option<S> {
        let t = *self.slot.get(id.0 as usize)?;
        vals.get(t as usize).cloned()
    }
}
