//! Calibration: run the float model over recorded scans and choose every int8 tensor's range.
//!
//! The tensor an int8 layer writes holds its output after ReLU (a fused ReLU is only a clamp), or
//! before tanh for the final layer (tanh is applied after dequantizing). Two methods:
//! - [`Method::MinMax`]: the smallest and largest value seen;
//! - [`Method::Percentile`]: the `p`-th and `(100 - p)`-th percentiles over all values of the
//!   tensor in all scans, which ignores rare outliers at the cost of clipping them.
//!
//! Percentiles are exact order statistics kept in bounded heaps (the `k` most extreme values, with
//! `k = ceil((1 - p/100) n)`), so thousands of scans need memory for the tails only. The input
//! range is always min/max: the scan's physical range is known and clipping it would only lose
//! information.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::ir::{preactivation, Activation, Graph, Op};

/// How activation ranges are chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    MinMax,
    /// Keep the central `p` percent: range = [(100 - p)-th percentile, p-th percentile].
    Percentile(f64),
}

impl Method {
    /// The percentile the outlier-robust method uses by default.
    pub const DEFAULT_PERCENTILE: f64 = 99.99;

    pub fn name(&self) -> String {
        match self {
            Method::MinMax => "min/max".to_string(),
            Method::Percentile(p) => format!("percentile {p}"),
        }
    }
}

impl std::str::FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "minmax" | "min-max" | "min/max" => Ok(Method::MinMax),
            "percentile" => Ok(Method::Percentile(Method::DEFAULT_PERCENTILE)),
            other => match other.strip_prefix("percentile:").map(str::parse::<f64>) {
                Some(Ok(p)) if p > 50.0 && p <= 100.0 => Ok(Method::Percentile(p)),
                _ => Err(format!("unknown calibration method `{other}` (minmax, percentile, percentile:P with 50 < P <= 100)")),
            },
        }
    }
}

/// What calibration saw, for reports and the generated header.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub method: Method,
    pub scans: usize,
    /// Where the scans came from (file and topic, or "bundled recorded scans").
    pub source: String,
    /// The int32 biases were corrected on the same scans ([`super::bias_correction`]).
    pub bias_corrected: bool,
}

impl Summary {
    /// `min/max`, or `min/max + bias correction`.
    pub fn describe_method(&self) -> String {
        if self.bias_corrected { format!("{} + bias correction", self.method.name()) } else { self.method.name() }
    }
}

/// Real ranges of the model input and of every computing layer's int8 tensor (Flatten excluded),
/// in execution order.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranges {
    pub input: (f32, f32),
    pub layers: Vec<(f32, f32)>,
    pub summary: Summary,
}

/// Calibration failures, naming the scan and value at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    #[error("no calibration scans: int8 needs at least one recorded scan to choose activation ranges")]
    Empty,
    #[error("calibration scan {scan} has {found} values, the model takes {expected}")]
    WrongLength { scan: usize, found: usize, expected: usize },
    #[error("calibration scan {scan}: value {index} is {value}; ranges must be finite (interpolate or clip invalid beams first)")]
    NonFinite { scan: usize, index: usize, value: f32 },
}

/// Exact lower and upper tails of a stream of values.
struct Tails {
    keep: usize,
    /// The `keep` largest values seen (a min-heap, so the smallest of them is on top).
    high: BinaryHeap<Reverse<Ordered>>,
    /// The `keep` smallest values seen (a max-heap).
    low: BinaryHeap<Ordered>,
    min: f32,
    max: f32,
}

/// f32 with a total order (values are checked finite before they get here).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ordered(f32);
impl Eq for Ordered {}
impl PartialOrd for Ordered {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Ordered {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

impl Tails {
    fn new(keep: usize) -> Tails {
        Tails { keep, high: BinaryHeap::new(), low: BinaryHeap::new(), min: f32::INFINITY, max: f32::NEG_INFINITY }
    }

    fn push(&mut self, v: f32) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
        if self.keep == 0 {
            return;
        }
        if self.high.len() < self.keep {
            self.high.push(Reverse(Ordered(v)));
        } else if self.high.peek().is_some_and(|Reverse(top)| v > top.0) {
            self.high.pop();
            self.high.push(Reverse(Ordered(v)));
        }
        if self.low.len() < self.keep {
            self.low.push(Ordered(v));
        } else if self.low.peek().is_some_and(|top| v < top.0) {
            self.low.pop();
            self.low.push(Ordered(v));
        }
    }

    /// `(lower, upper)`: the `keep`-th smallest and largest values, or min/max without tails.
    fn range(&self) -> (f32, f32) {
        if self.keep == 0 {
            return (self.min, self.max);
        }
        let lo = self.low.peek().map_or(self.min, |o| o.0);
        let hi = self.high.peek().map_or(self.max, |Reverse(o)| o.0);
        (lo, hi)
    }
}

/// Runs `graph` over `scans` (model inputs, already laid out for the model) and collects ranges.
/// `progress` is called after each scan with the number done.
pub fn calibrate(
    graph: &Graph,
    scans: &[Vec<f32>],
    method: Method,
    source: &str,
    progress: &mut dyn FnMut(usize),
) -> Result<Ranges, CalibrationError> {
    if scans.is_empty() {
        return Err(CalibrationError::Empty);
    }
    let expected = graph.input.elements();
    for (scan, values) in scans.iter().enumerate() {
        if values.len() != expected {
            return Err(CalibrationError::WrongLength { scan, found: values.len(), expected });
        }
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CalibrationError::NonFinite { scan, index, value });
        }
    }
    let keep_for = |elements: usize| match method {
        Method::MinMax => 0,
        Method::Percentile(p) => (((100.0 - p) / 100.0) * (elements * scans.len()) as f64).ceil() as usize,
    };
    let computing: Vec<_> = graph.nodes.iter().filter(|n| !matches!(n.op, Op::Flatten { .. })).collect();
    let mut tails: Vec<Tails> = computing.iter().map(|n| Tails::new(keep_for(n.output().elements()))).collect();
    let mut input = (f32::INFINITY, f32::NEG_INFINITY);
    for (done, scan) in scans.iter().enumerate() {
        for &v in scan {
            input = (input.0.min(v), input.1.max(v));
        }
        let mut x = scan.clone();
        for (node, tail) in computing.iter().zip(tails.iter_mut()) {
            let mut y = preactivation(&node.op, &x);
            if node.op.activation() == Activation::Relu {
                y.iter_mut().for_each(|v| *v = v.max(0.0));
            }
            y.iter().for_each(|&v| tail.push(v));
            // The next layer sees the activated value (tanh only ever ends the graph).
            if node.op.activation() == Activation::Tanh {
                y.iter_mut().for_each(|v| *v = v.tanh());
            }
            x = y;
        }
        progress(done + 1);
    }
    Ok(Ranges {
        input,
        layers: tails.iter().map(Tails::range).collect(),
        summary: Summary { method, scans: scans.len(), source: source.to_string(), bias_corrected: false },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tails_give_exact_order_statistics() {
        // 0..1000: keep 10 -> the 10th largest is 990, the 10th smallest is 9.
        let mut t = Tails::new(10);
        for v in (0..1000).rev() {
            t.push(v as f32);
        }
        assert_eq!(t.range(), (9.0, 990.0));
        let mut t = Tails::new(0);
        [3.0, -2.0, 7.5].into_iter().for_each(|v| t.push(v));
        assert_eq!(t.range(), (-2.0, 7.5));
    }

    #[test]
    fn methods_parse() {
        assert_eq!("minmax".parse::<Method>(), Ok(Method::MinMax));
        assert_eq!("percentile:99.9".parse::<Method>(), Ok(Method::Percentile(99.9)));
        assert!("percentile:20".parse::<Method>().is_err());
        assert!("mse".parse::<Method>().is_err());
    }
}

#[cfg(test)]
mod bad_input {
    use super::*;
    use crate::ir::{Activation, Conv1d, Dense, Graph, Node, Shape, Source};

    /// conv (k2, s1, 1 -> 1 channel, weights [1, 1]) then dense 3 -> 1: small enough to reason about.
    fn graph(conv_weight: [f32; 2]) -> Graph {
        Graph {
            metadata: crate::metadata::Metadata::resolve(4, &[], &[]).expect("defaults"),
            source: Source {
                file_name: "hand.onnx".into(),
                sha256: String::new(),
                input_name: "x".into(),
                output_name: "y".into(),
                input_shape: vec![1, 4, 1],
                metadata: vec![],
            },
            input: Shape::Sequence { len: 4, channels: 1 },
            nodes: vec![
                Node {
                    name: "conv".into(),
                    input: Shape::Sequence { len: 4, channels: 1 },
                    op: crate::ir::Op::Conv1d(Conv1d {
                        in_len: 4,
                        in_channels: 1,
                        out_channels: 1,
                        kernel: 2,
                        stride: 1,
                        dilation: 1,
                        weight: conv_weight.to_vec(),
                        bias: vec![0.0],
                        activation: Activation::Relu,
                    }),
                },
                Node { name: "flatten".into(), input: Shape::Sequence { len: 3, channels: 1 }, op: crate::ir::Op::Flatten { len: 3, channels: 1 } },
                Node {
                    name: "dense".into(),
                    input: Shape::Vector { len: 3 },
                    op: crate::ir::Op::Dense(Dense { in_features: 3, out_features: 1, weight: vec![0.5, -0.5, 0.25], bias: vec![0.1], activation: Activation::Tanh }),
                },
            ],
        }
    }

    #[test]
    fn bad_calibration_sets_are_refused_naming_the_scan() {
        let g = graph([1.0, 1.0]);
        let mut none = |_| {};
        assert_eq!(calibrate(&g, &[], Method::MinMax, "t", &mut none), Err(CalibrationError::Empty));
        let wrong = vec![vec![1.0; 4], vec![1.0; 5]];
        assert_eq!(calibrate(&g, &wrong, Method::MinMax, "t", &mut none), Err(CalibrationError::WrongLength { scan: 1, found: 5, expected: 4 }));
        let nan = vec![vec![1.0; 4], vec![1.0, 2.0, f32::NAN, 1.0]];
        assert!(matches!(calibrate(&g, &nan, Method::MinMax, "t", &mut none), Err(CalibrationError::NonFinite { scan: 1, index: 2, .. })));
        let inf = vec![vec![f32::INFINITY, 1.0, 1.0, 1.0]];
        assert!(matches!(calibrate(&g, &inf, Method::MinMax, "t", &mut none), Err(CalibrationError::NonFinite { scan: 0, index: 0, .. })));
        let text = CalibrationError::WrongLength { scan: 1, found: 5, expected: 4 }.to_string();
        assert!(text.contains("scan 1") && text.contains('5') && text.contains('4'), "{text}");
    }

    #[test]
    fn hand_computed_ranges() {
        // Input [1, 2, 3, 4]: conv (sum of neighbours) = [3, 5, 7], relu keeps them;
        // dense = 0.5*3 - 0.5*5 + 0.25*7 + 0.1 = 0.85 (before tanh).
        let g = graph([1.0, 1.0]);
        let r = calibrate(&g, &[vec![1.0, 2.0, 3.0, 4.0]], Method::MinMax, "t", &mut |_| {}).expect("calibrates");
        assert_eq!(r.input, (1.0, 4.0));
        assert_eq!(r.layers[0], (3.0, 7.0));
        assert!((r.layers[1].0 - 0.85).abs() < 1e-6 && (r.layers[1].1 - 0.85).abs() < 1e-6);
    }

    /// A tensor that is constant zero (here: a conv whose weights are all zero) has a zero-width
    /// range: it quantizes with the documented fallback (scale 1, zero point 0), the zero-weight
    /// channel gets weight scale 1, and the int8 model still runs and outputs what the float one
    /// does (tanh(0.1) from the dense bias alone).
    #[test]
    fn constant_zero_tensor_falls_back_to_a_representable_scale() {
        let g = graph([0.0, 0.0]);
        let scans = vec![vec![1.0, 2.0, 3.0, 4.0], vec![4.0, 3.0, 2.0, 1.0]];
        let r = calibrate(&g, &scans, Method::MinMax, "t", &mut |_| {}).expect("calibrates");
        assert_eq!(r.layers[0], (0.0, 0.0));
        let q = crate::quantize::quantize(&g, &r).expect("quantizes");
        assert_eq!(q.layers[0].output, crate::quantize::QuantParams { scale: 1.0, zero_point: 0 });
        assert_eq!(q.layers[0].weight_scale, vec![1.0]);
        for scan in &scans {
            let got = crate::quantize::reference::run(&q, scan)[0];
            let want = crate::ir::evaluate(&g, scan)[0];
            assert!((got - want).abs() < 0.01, "{got} vs {want}");
        }
    }
}
