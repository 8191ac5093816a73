//! Compile a model with the library and run it on a recording.
//!
//! ```text
//! cargo run --release --example compile_and_run -- [MODEL] [RECORDING]
//! ```
//!
//! (defaults: `models/tinylidarnet_s.onnx` and the bundled `models/data/recorded_scans.mcap`).
//! It imports the ONNX model, calibrates it to int8 on the recording's scans, writes the generated
//! module to `target/<model>_int8.rs` (drop it into firmware as `mod <model>_int8;`), then runs the
//! int8 model, through the compiler's reference interpreter (the generated code matches it bit for
//! bit), on every scan and maps its outputs to commands with the shared runtime, as a driver would.

use std::error::Error;
use std::path::{Path, PathBuf};

use tinylidar_compile::quantize::{self, reference};
use tinylidar_compile::plan::Plan;
use tinylidar_compile::{check, codegen, emit, import, Quantization};
use tinylidar_runtime::{CommandConfig, CommandMapper, LinearMap};

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let model = PathBuf::from(args.next().unwrap_or_else(|| "models/tinylidarnet_s.onnx".into()));
    let recording = PathBuf::from(args.next().unwrap_or_else(|| "models/data/recorded_scans.mcap".into()));

    // Import (ONNX -> our IR) and read the recording onto the model's beam layout, preprocessed as
    // the runtime does on the car.
    let graph = import::import_path(&model)?;
    let scans = tinylidar_scans::open(&recording)?.read_scans(None, |_, _| {})?;
    let inputs = check::model_inputs(&scans, &graph.metadata)?;

    // Calibrate and quantize to int8, then generate and write the module.
    let name = format!("{}_int8", emit::module_name(&model));
    let label = format!("scans of {}", recording.display());
    let calibrate = Quantization::Calibrate { scans: &inputs, choice: quantize::Choice::Best, source: &label, progress: &mut |_, _| {} };
    let int8 = tinylidar_compile::compile(graph.clone(), calibrate, &codegen::Options::named(&name))?;
    let Plan::Int8(plan) = &int8.plan else { return Err("an int8 compilation planned fp32".into()) };
    let out = Path::new("target").join(format!("{name}.rs"));
    emit::write_module(&int8.module, &out)?;
    println!("wrote {} and its weights file ({} B arena)", out.display(), plan.arena_bytes);

    // Run it: int8 in, int8 out, dequantized, then the model's declared output maps.
    let meta = &graph.metadata;
    let mut commands = CommandMapper::new(CommandConfig::new(
        LinearMap::new(meta.steering.offset.value as f32, meta.steering.scale.value as f32),
        LinearMap::new(meta.speed.offset.value as f32, meta.speed.scale.value as f32),
    ))?;
    let q = &plan.graph;
    let first_s = scans.scans.first().map_or(0.0, |s| s.stamp.as_secs_f64());
    println!("scan time_s steering_rad speed_mps");
    for (index, (scan, input)) in scans.scans.iter().zip(&inputs).enumerate() {
        let now_us = ((scan.stamp.as_secs_f64() - first_s) * 1e6) as u64;
        commands.feed_scan(now_us);
        let outputs = q.finish(&reference::run_quantized(q, &reference::quantize_input(q, input)));
        let command = commands.command(outputs[0], outputs[1], now_us).command;
        if index % 40 == 0 {
            println!("{index} {:.3} {:+.4} {:.3}", scan.stamp.as_secs_f64(), command.steering_rad, command.speed_mps);
        }
    }
    Ok(())
}
