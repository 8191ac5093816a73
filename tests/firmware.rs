//! The firmware core on the host with a real generated module.
use tinylidar_models::models::tinylidarnet_s_int8 as s_int8;
use tinylidar_runtime::firmware::{Firmware, Model};

tinylidar_runtime::firmware_model!(
    /// TinyLidarNet-S int8.
    pub SInt8 = tinylidar_models::models::tinylidarnet_s_int8, Int8
);

#[test]
fn macro_model_reports_the_module() {
    let m = SInt8::new();
    let info = m.info();
    assert_eq!(usize::from(info.input_len), s_int8::INPUT_LEN);
    let fw = Firmware::<SInt8, 1081, 271>::new(SInt8::new(), tinylidar_runtime::model_contract!(s_int8));
    assert!(fw.is_ok());
}
