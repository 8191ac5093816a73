//! The scan pipeline: all five steps behind one `process` call.

use crate::error::{LayoutRole, ScanError};
use crate::filter::{clip, interpolate_invalid};
use crate::layout::BeamLayout;
use crate::median::TemporalMedian;
use crate::resample::{check_resample, resample_strided, BeamMapping};

/// Clip distance the TinyLidarNet models were trained with, metres (the Hokuyo's range,
/// [`contract::default::RANGE_MAX_M`](crate::contract::default::RANGE_MAX_M)).
pub const DEFAULT_RANGE_MAX_M: f32 = crate::contract::default::RANGE_MAX_M as f32;

/// Value given to model beams outside the sensor's field of view.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum OutOfViewFill {
    /// `range_max_m`: "nothing seen" (default).
    RangeMax,
    /// A fixed range in metres, within `[0, range_max_m]`.
    Constant(f32),
}

/// Scan-side settings. Build with [`ScanConfig::new`] (or `default()`) and `with_*`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub struct ScanConfig {
    /// Full (undecimated) layout the model was trained on.
    pub model_layout: BeamLayout,
    /// Ranges at or below this are invalid (the sensor's `range_min`), metres.
    pub range_min_m: f32,
    /// Clip distance, metres.
    pub range_max_m: f32,
    /// Step 1 on or off. Off: invalid ranges go on to the median and are then clipped
    /// (NaN and +inf to `range_max_m`, negatives and -inf to 0).
    pub interpolate_invalid: bool,
    /// Step 5: keep every `decimation`-th model beam (1 = off, 2 for M, 4 for S variants).
    pub decimation: usize,
    /// Value for model beams the sensor does not see.
    pub out_of_view: OutOfViewFill,
}

impl Default for ScanConfig {
    fn default() -> Self {
        Self::new()
    }
}

impl ScanConfig {
    /// Model layout Hokuyo UST-10LX, `range_min_m` 0, `range_max_m` 10, interpolation on,
    /// no decimation, out-of-view beams at `range_max_m`.
    pub const fn new() -> Self {
        ScanConfig {
            model_layout: BeamLayout::HOKUYO_UST10LX,
            range_min_m: 0.0,
            range_max_m: DEFAULT_RANGE_MAX_M,
            interpolate_invalid: true,
            decimation: 1,
            out_of_view: OutOfViewFill::RangeMax,
        }
    }
    /// Sets the model's full layout.
    pub const fn with_model_layout(mut self, layout: BeamLayout) -> Self {
        self.model_layout = layout;
        self
    }
    /// Sets the sensor's minimum valid range, metres.
    pub const fn with_range_min_m(mut self, range_min_m: f32) -> Self {
        self.range_min_m = range_min_m;
        self
    }
    /// Sets the clip distance, metres.
    pub const fn with_range_max_m(mut self, range_max_m: f32) -> Self {
        self.range_max_m = range_max_m;
        self
    }
    /// Turns invalid-beam interpolation on or off.
    pub const fn with_interpolation(mut self, on: bool) -> Self {
        self.interpolate_invalid = on;
        self
    }
    /// Sets the decimation factor (1, 2, 4, ...).
    pub const fn with_decimation(mut self, factor: usize) -> Self {
        self.decimation = factor;
        self
    }
    /// Sets the value for model beams outside the sensor's view.
    pub const fn with_out_of_view(mut self, fill: OutOfViewFill) -> Self {
        self.out_of_view = fill;
        self
    }

    /// Layout of the pipeline's output: the model layout after decimation.
    pub fn output_layout(&self) -> Result<BeamLayout, ScanError> {
        self.model_layout.validate(LayoutRole::Model)?;
        self.model_layout.decimated(self.decimation)
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ScanError> {
        if !(self.range_min_m.is_finite() && self.range_min_m >= 0.0) {
            return Err(ScanError::RangeMin {
                range_min_m: self.range_min_m,
            });
        }
        if !(self.range_max_m.is_finite() && self.range_max_m > self.range_min_m) {
            return Err(ScanError::RangeMax {
                range_max_m: self.range_max_m,
            });
        }
        if let OutOfViewFill::Constant(value_m) = self.out_of_view {
            if !(value_m >= 0.0 && value_m <= self.range_max_m) {
                return Err(ScanError::OutOfViewFill { value_m });
            }
        }
        self.output_layout().map(|_| ())
    }

    fn out_of_view_m(&self) -> f32 {
        match self.out_of_view {
            OutOfViewFill::RangeMax => self.range_max_m,
            OutOfViewFill::Constant(v) => v,
        }
    }
}

/// What `process` did to one scan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub struct ScanReport {
    /// Invalid beams replaced in step 1.
    pub invalid_replaced: usize,
    /// Scans the temporal median combined (1 when the median is off).
    pub scans_in_median: usize,
    /// Sensor beams changed by clipping in step 3.
    pub clipped: usize,
    /// Output beams outside the sensor's field of view.
    pub out_of_view: usize,
}

/// Scan preprocessing from `SENSOR_BEAMS` raw ranges to the model's `MODEL_BEAMS` inputs,
/// with a temporal median over `MEDIAN_K` scans (0 or 1 turns the median off; 0 also
/// drops its buffer).
///
/// Memory: `(MEDIAN_K + 1) * SENSOR_BEAMS * 4` bytes (about 26 KB for 1081 beams, K = 5);
/// place it in a `static` cell on small MCUs rather than on the stack.
#[derive(Debug, Clone)]
pub struct ScanPipeline<const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize, const MEDIAN_K: usize>
{
    config: ScanConfig,
    median: TemporalMedian<SENSOR_BEAMS, MEDIAN_K>,
    work: [f32; SENSOR_BEAMS],
}

impl<const SENSOR_BEAMS: usize, const MODEL_BEAMS: usize, const MEDIAN_K: usize>
    ScanPipeline<SENSOR_BEAMS, MODEL_BEAMS, MEDIAN_K>
{
    /// Builds a pipeline after validating `config` and checking that the model layout after
    /// decimation has `MODEL_BEAMS` beams ([`ScanError::OutputLength`] otherwise).
    pub fn new(config: ScanConfig) -> Result<Self, ScanError> {
        config.validate()?;
        let out = config.output_layout()?;
        if out.beams != MODEL_BEAMS {
            return Err(ScanError::OutputLength {
                expected: out.beams,
                actual: MODEL_BEAMS,
            });
        }
        Ok(ScanPipeline {
            config,
            median: TemporalMedian::new(),
            work: [0.0; SENSOR_BEAMS],
        })
    }

    /// The configuration in force.
    pub fn config(&self) -> &ScanConfig {
        &self.config
    }

    /// Changes the sensor's minimum valid range (a scan message may carry its own), after
    /// validating the changed configuration; on error nothing changes.
    pub fn set_range_min_m(&mut self, range_min_m: f32) -> Result<(), ScanError> {
        let config = self.config.with_range_min_m(range_min_m);
        config.validate()?;
        self.config = config;
        Ok(())
    }

    /// Scans currently held by the temporal median (0 when it is off).
    pub fn scans_held(&self) -> usize {
        self.median.len()
    }

    /// Forgets the median history (e.g. after a sensor restart or a long gap).
    pub fn reset(&mut self) {
        self.median.reset();
    }

    /// Runs one scan through the pipeline into `out`.
    ///
    /// `sensor` is the scan's layout (a ROS node passes the message's `angle_min`,
    /// `angle_increment` and `ranges.len()`); it must have `SENSOR_BEAMS` beams and `ranges`
    /// must have as many entries. On error `out` and the median history are unchanged.
    /// On success every output is finite and within `[0, range_max_m]`.
    pub fn process(
        &mut self,
        ranges: &[f32],
        sensor: &BeamLayout,
        out: &mut [f32; MODEL_BEAMS],
    ) -> Result<ScanReport, ScanError> {
        if sensor.beams != SENSOR_BEAMS {
            return Err(ScanError::SensorBeams {
                expected: SENSOR_BEAMS,
                actual: sensor.beams,
            });
        }
        let cfg = self.config;
        check_resample(ranges, sensor, &cfg.model_layout)?;
        let mut report = ScanReport {
            scans_in_median: 1,
            ..ScanReport::default()
        };

        // Step 1 works on a copy so a rejected scan leaves no trace.
        for (w, r) in self.work.iter_mut().zip(ranges) {
            *w = *r;
        }
        if cfg.interpolate_invalid {
            report.invalid_replaced = interpolate_invalid(&mut self.work, cfg.range_min_m)?;
        }
        if MEDIAN_K >= 2 {
            self.median.push(&self.work);
            report.scans_in_median = self.median.median_into(&mut self.work);
        }
        report.clipped = clip(&mut self.work, cfg.range_max_m)?;
        let mapping = BeamMapping::new(sensor, &cfg.model_layout);
        report.out_of_view = resample_strided(
            &self.work,
            &mapping,
            cfg.decimation,
            out,
            cfg.out_of_view_m(),
        );
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: BeamLayout = BeamLayout::new(5, -0.2, 0.1);

    #[test]
    fn new_checks_model_beams_against_layout_and_decimation() {
        let cfg = ScanConfig::new().with_decimation(2);
        assert!(ScanPipeline::<1081, 541, 5>::new(cfg).is_ok());
        assert_eq!(
            ScanPipeline::<1081, 1081, 5>::new(cfg).err(),
            Some(ScanError::OutputLength {
                expected: 541,
                actual: 1081
            })
        );
        assert_eq!(
            ScanPipeline::<1081, 1081, 5>::new(ScanConfig::new().with_range_max_m(-1.0)).err(),
            Some(ScanError::RangeMax { range_max_m: -1.0 })
        );
        assert_eq!(
            ScanPipeline::<1081, 1081, 5>::new(
                ScanConfig::new().with_out_of_view(OutOfViewFill::Constant(11.0))
            )
            .err(),
            Some(ScanError::OutOfViewFill { value_m: 11.0 })
        );
    }

    #[test]
    fn wrong_length_and_wrong_layout_are_named() {
        let cfg = ScanConfig::new().with_model_layout(SMALL);
        let mut p = ScanPipeline::<5, 5, 1>::new(cfg).unwrap();
        let mut out = [0.0; 5];
        assert_eq!(
            p.process(&[1.0; 4], &SMALL, &mut out),
            Err(ScanError::ScanLength {
                expected: 5,
                actual: 4
            })
        );
        assert_eq!(
            p.process(&[1.0; 5], &BeamLayout::new(6, -0.2, 0.1), &mut out),
            Err(ScanError::SensorBeams {
                expected: 5,
                actual: 6
            })
        );
    }

    #[test]
    fn all_steps_on_a_small_scan() {
        // Identity layout, K = 3, range_max 4 m, range_min 0.1 m.
        let cfg = ScanConfig::new()
            .with_model_layout(SMALL)
            .with_range_min_m(0.1)
            .with_range_max_m(4.0);
        let mut p = ScanPipeline::<5, 5, 3>::new(cfg).unwrap();
        let mut out = [0.0; 5];

        // Scan 1: beam 1 (0.05 <= range_min) -> (1 + 3) / 2 = 2; beam 4 (9) clipped to 4.
        let r = p.process(&[1.0, 0.05, 3.0, 3.0, 9.0], &SMALL, &mut out).unwrap();
        assert_eq!(out, [1.0, 2.0, 3.0, 3.0, 4.0]);
        assert_eq!(
            r,
            ScanReport {
                invalid_replaced: 1,
                scans_in_median: 1,
                clipped: 1,
                out_of_view: 0
            }
        );

        // Scan 2: median of two = mean: (1+3)/2 = 2, (2+2)/2 = 2, (3+1)/2 = 2, (3+3)/2 = 3,
        // and beam 4 (9 + 1) / 2 = 5 before clipping -> 4.
        let r = p.process(&[3.0, 2.0, 1.0, 3.0, 1.0], &SMALL, &mut out).unwrap();
        assert_eq!(out, [2.0, 2.0, 2.0, 3.0, 4.0]);
        assert_eq!(r.scans_in_median, 2);

        // A scan with nothing valid is rejected and does not enter the history.
        assert_eq!(
            p.process(&[f32::NAN; 5], &SMALL, &mut out),
            Err(ScanError::NoValidBeam { beams: 5 })
        );
        assert_eq!(out, [2.0, 2.0, 2.0, 3.0, 4.0]);

        // Scan 3: medians of {1,3,2}=2, {2,2,2}=2, {3,1,2}=2, {3,3,0.5}=3, {9,1,2}=2.
        let r = p.process(&[2.0, 2.0, 2.0, 0.5, 2.0], &SMALL, &mut out).unwrap();
        assert_eq!(out, [2.0, 2.0, 2.0, 3.0, 2.0]);
        assert_eq!(r.scans_in_median, 3);
    }

    #[test]
    fn decimated_pipeline_picks_model_beams_0_2_4() {
        let cfg = ScanConfig::new().with_model_layout(SMALL).with_decimation(2);
        let mut p = ScanPipeline::<5, 3, 0>::new(cfg).unwrap();
        let mut out = [0.0; 3];
        p.process(&[1.0, 2.0, 3.0, 4.0, 5.0], &SMALL, &mut out).unwrap();
        assert_eq!(out, [1.0, 3.0, 5.0]);
    }
}
