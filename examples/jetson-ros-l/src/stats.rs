//! Counters and latency samples for the status line and the exit summary.

use std::time::Duration;

/// Latency samples of one window (or of the whole run), in microseconds.
#[derive(Debug, Clone, Default)]
pub struct Samples(Vec<u32>);

impl Samples {
    pub fn push(&mut self, d: Duration) {
        self.0.push(u32::try_from(d.as_micros()).unwrap_or(u32::MAX));
    }

    /// The `q`-quantile (0..=1, nearest rank) in microseconds; `None` without samples.
    pub fn quantile_us(&mut self, q: f64) -> Option<u32> {
        if self.0.is_empty() {
            return None;
        }
        self.0.sort_unstable();
        let rank = ((q * self.0.len() as f64).ceil() as usize).clamp(1, self.0.len());
        self.0.get(rank - 1).copied()
    }

    /// Moves `other`'s samples into `self`.
    pub fn append(&mut self, other: &mut Samples) {
        self.0.append(&mut other.0);
    }
}

/// What the node did, counted.
#[derive(Debug, Clone, Default)]
pub struct Counters {
    /// Scans taken from the transport.
    pub received: u64,
    /// Scans that produced a published command.
    pub commanded: u64,
    /// Scans the preprocessing refused.
    pub rejected: u64,
    /// Scans dropped unprocessed because newer ones were waiting (queue full).
    pub dropped: u64,
    /// Scans the transport knows were published but never reached the node (ROS 2: gaps in the
    /// publisher's sequence numbers: lost on the network under best effort, or overwritten in the
    /// DDS reader's cache). `None` where the transport cannot tell (ROS 1).
    pub missed: Option<u64>,
    /// Neutral commands published by the fail-safe.
    pub fail_safe: u64,
    /// Commands the transport failed to publish.
    pub publish_errors: u64,
}

/// One window of the status line, or the whole run.
#[derive(Debug, Clone, Default)]
pub struct Window {
    pub counters: Counters,
    /// Scan arrival to command published.
    pub latency: Samples,
    /// The model alone.
    pub inference: Samples,
    /// The last rejection's reason, for the log line.
    pub last_rejection: Option<String>,
}

impl Window {
    /// The status line: rate, latency percentiles, drops.
    pub fn line(&mut self, elapsed: Duration) -> String {
        let c = &self.counters;
        let rate = c.commanded as f64 / elapsed.as_secs_f64().max(1e-9);
        let ms = |us: Option<u32>| us.map_or_else(|| "-".to_string(), |us| format!("{:.3}", f64::from(us) / 1e3));
        let mut line = format!(
            "{rate:.1} Hz, latency ms p50 {} p99 {} max {}, inference ms p50 {}, dropped {}, rejected {}, fail-safe {}",
            ms(self.latency.quantile_us(0.5)),
            ms(self.latency.quantile_us(0.99)),
            ms(self.latency.quantile_us(1.0)),
            ms(self.inference.quantile_us(0.5)),
            c.dropped,
            c.rejected,
            c.fail_safe,
        );
        if let Some(missed) = c.missed {
            line.push_str(&format!(", missed {missed}"));
        }
        if c.publish_errors > 0 {
            line.push_str(&format!(", publish errors {}", c.publish_errors));
        }
        if let Some(reason) = &self.last_rejection {
            line.push_str(&format!(" (last rejected: {reason})"));
        }
        line
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_quantiles() {
        let mut s = Samples::default();
        assert_eq!(s.quantile_us(0.5), None);
        for us in (1..=100).rev() {
            s.push(Duration::from_micros(us));
        }
        assert_eq!(s.quantile_us(0.5), Some(50));
        assert_eq!(s.quantile_us(0.99), Some(99));
        assert_eq!(s.quantile_us(1.0), Some(100));
        assert_eq!(s.quantile_us(0.0), Some(1));
    }
}
