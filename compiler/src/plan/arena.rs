//! int8 memory plan: every activation gets an offset in one byte arena, decided at compile time.
//!
//! The graph is a chain, so only a layer's input and output are alive while it runs. Tensors are
//! placed at either end of the arena in turn (input at the low end, output at the high end, the
//! next output at the low end again...), so a layer's input and output never overlap and the arena
//! needs `max(input + output)` bytes. Where that sum sets the arena size, a convolution may instead
//! write over its own input ("in place"): it computes one output row (all channels) into a small
//! stack buffer and then stores it, and that is safe when the row it stores never reaches input a
//! later row still reads, i.e. `out_channels <= stride * in_channels` (row `t` ends at byte
//! `(t + 1) out_channels`, row `t + 1` starts reading at `(t + 1) stride in_channels`).
//!
//! For TinyLidarNet L this gives 7,513 B: the quantized scan (1,081 B) next to conv1's output
//! (268 x 24 = 6,432 B); conv2 runs in place. TFLite Micro needs 17,184 B for the same model.

use crate::quantize::{QGraph, QKind};

/// A byte range in the arena.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Region {
    pub offset: usize,
    pub len: usize,
}

impl Region {
    pub fn end(&self) -> usize {
        self.offset + self.len
    }

    fn overlaps(&self, other: &Region) -> bool {
        self.offset < other.end() && other.offset < self.end()
    }
}

/// One layer's reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArenaStep {
    /// Index into [`QGraph::layers`].
    pub layer: usize,
    pub reads: Region,
    pub writes: Region,
    /// The output overwrites the input row by row (see the module docs).
    pub in_place: bool,
}

/// The plan handed to the int8 code generator.
#[derive(Debug, Clone, PartialEq)]
pub struct ArenaPlan {
    pub graph: QGraph,
    /// Where the quantized model input lives.
    pub input: Region,
    pub steps: Vec<ArenaStep>,
    pub arena_bytes: usize,
}

impl ArenaPlan {
    /// Where the final int8 outputs are.
    pub fn output(&self) -> Region {
        self.steps.last().map_or(self.input, |s| s.writes)
    }

    /// Largest stack buffer a layer uses (one output row of an in-place or any convolution).
    pub fn row_buffer_bytes(&self) -> usize {
        self.graph.layers.iter().filter(|l| matches!(l.kind, QKind::Conv1d { .. })).map(|l| l.kind.out_channels()).max().unwrap_or(0)
    }
}

/// May `kind` write its output over its input?
pub fn in_place_safe(kind: &QKind) -> bool {
    match *kind {
        QKind::Conv1d { in_channels, out_channels, stride, .. } => {
            out_channels <= stride * in_channels && kind.output_elements() <= kind.input_elements()
        }
        QKind::Dense { .. } => false,
    }
}

/// Plans the arena of a quantized graph.
pub fn plan(graph: QGraph) -> ArenaPlan {
    let sizes: Vec<(usize, usize, bool)> =
        graph.layers.iter().map(|l| (l.kind.input_elements(), l.kind.output_elements(), in_place_safe(&l.kind))).collect();
    let input_len = graph.input_len();
    // Lower bound: each layer needs its input and output side by side, or just the larger of the
    // two when it can run in place.
    let mut arena = sizes.iter().map(|&(a, b, in_place)| if in_place { a.max(b) } else { a + b }).max().unwrap_or(0).max(input_len);
    loop {
        match place(&sizes, input_len, arena) {
            Ok((input, steps)) => return ArenaPlan { graph, input, steps, arena_bytes: arena.max(1) },
            // A placement choice left too little room: grow the arena to what that layer needed.
            Err(needed) => arena = needed.max(arena + 1),
        }
    }
}

/// Places every tensor in an arena of `arena` bytes, or returns the arena size that would let the
/// first layer that does not fit be placed.
fn place(sizes: &[(usize, usize, bool)], input_len: usize, arena: usize) -> Result<(Region, Vec<ArenaStep>), usize> {
    let input = Region { offset: 0, len: input_len };
    let mut current = input;
    let mut steps = Vec::with_capacity(sizes.len());
    for (layer, &(_, out_len, in_place_ok)) in sizes.iter().enumerate() {
        let low = Region { offset: 0, len: out_len };
        let high = Region { offset: arena.saturating_sub(out_len), len: out_len };
        let same = Region { offset: current.offset, len: out_len };
        let (writes, in_place) = if out_len <= arena && !low.overlaps(&current) {
            (low, false)
        } else if out_len <= arena && !high.overlaps(&current) {
            (high, false)
        } else if in_place_ok && same.end() <= arena {
            (same, true)
        } else {
            // Smallest arena with room above the input for the output.
            return Err(current.end() + out_len);
        };
        steps.push(ArenaStep { layer, reads: current, writes, in_place });
        current = writes;
    }
    Ok((input, steps))
}
