//! Memory planning: where every activation lives while the model runs, decided at compile time.
//!
//! One [`Plan`] whatever the precision: an fp32 graph gets two ping-pong scratch buffers
//! ([`ping_pong`]), an int8 graph one byte arena with fixed offsets ([`arena`]). Both rely on the IR
//! being a chain: a layer's input is dead once the layer has run.

pub mod arena;
pub mod ping_pong;

pub use arena::{ArenaPlan, ArenaStep, Region};
pub use ping_pong::{Location, PingPongPlan, Step};

use crate::ir::Graph;
use crate::quantize::QGraph;

/// The memory plan of one model, handed to the report and the code generator.
#[derive(Debug, Clone, PartialEq)]
pub enum Plan {
    /// fp32: the float graph and its two scratch buffers.
    Fp32(PingPongPlan),
    /// int8: the quantized graph and its arena.
    Int8(ArenaPlan),
}

impl Plan {
    /// Plans a float graph (fp32 module).
    pub fn fp32(graph: Graph) -> Plan {
        Plan::Fp32(ping_pong::plan(graph))
    }

    /// Plans a quantized graph (int8 module).
    pub fn int8(graph: QGraph) -> Plan {
        Plan::Int8(arena::plan(graph))
    }

    /// `"fp32"` or `"int8"`.
    pub fn precision(&self) -> &'static str {
        match self {
            Plan::Fp32(_) => "fp32",
            Plan::Int8(_) => "int8",
        }
    }

    /// The model's scan layout and output maps.
    pub fn metadata(&self) -> &crate::metadata::Metadata {
        match self {
            Plan::Fp32(p) => &p.graph.metadata,
            Plan::Int8(p) => &p.graph.metadata,
        }
    }

    /// Where the model came from.
    pub fn source(&self) -> &crate::ir::Source {
        match self {
            Plan::Fp32(p) => &p.graph.source,
            Plan::Int8(p) => &p.graph.source,
        }
    }
}
