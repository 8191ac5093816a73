//! fp32 memory plan: which of two scratch buffers every layer reads and writes.
//!
//! The IR is a chain, so a layer's input dies as soon as the layer has run. Two buffers used in turn
//! (ping-pong) are therefore enough; each is as large as the largest activation that lands in it.
//! The model input stays in the caller's array, the model output goes into the returned array, and
//! Flatten writes nothing (channels-last data is already in flatten order), so it leaves the data
//! where it is and does not flip buffers.

use crate::ir::{Graph, NodeId, Op};

/// Where an activation lives while the model runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Location {
    /// The caller's input array.
    Input,
    /// One of the two scratch buffers (index 0 = ping, 1 = pong).
    Scratch(usize),
    /// The array `predict` returns.
    Output,
}

/// One layer's reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    pub node: NodeId,
    pub reads: Location,
    pub writes: Location,
}

/// The memory plan handed to the code generator: the graph, the execution steps and the sizes of the
/// two scratch buffers in elements.
#[derive(Debug, Clone, PartialEq)]
pub struct PingPongPlan {
    pub graph: Graph,
    pub steps: Vec<Step>,
    /// Elements of the ping and pong buffers (0 when a buffer is never used).
    pub scratch_elements: [usize; 2],
}

impl PingPongPlan {
    /// Elements each scratch buffer is declared with: an unused buffer still gets one element, so
    /// the generated arrays never have length zero.
    pub fn declared_scratch_elements(&self) -> [usize; 2] {
        self.scratch_elements.map(|n| n.max(1))
    }
}

/// Assigns buffers for a validated graph.
pub fn plan(graph: Graph) -> PingPongPlan {
    let mut steps = Vec::with_capacity(graph.nodes.len());
    let mut scratch_elements = [0usize; 2];
    let mut current = Location::Input;
    let mut next_scratch = 0usize;
    let last = graph.nodes.len().saturating_sub(1);
    for (index, node) in graph.nodes.iter().enumerate() {
        let writes = match node.op {
            Op::Flatten { .. } => current,
            _ if index == last => Location::Output,
            _ => {
                let buffer = next_scratch;
                next_scratch = 1 - next_scratch;
                let elements = node.output().elements();
                scratch_elements[buffer] = scratch_elements[buffer].max(elements);
                Location::Scratch(buffer)
            }
        };
        steps.push(Step { node: NodeId(index), reads: current, writes });
        current = writes;
    }
    PingPongPlan { graph, steps, scratch_elements }
}
