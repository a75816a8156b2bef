//! The optional features' conversions: `serde` round trips and `mint` interop.

#[cfg(feature = "serde")]
mod serde_round_trips {
    use cga_core::{DualLine, DualSphere, Motor, Multivector, Point, Rotor};

    fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned + PartialEq + core::fmt::Debug>(
        value: T,
    ) -> String {
        let json = serde_json::to_string(&value).unwrap();
        assert_eq!(serde_json::from_str::<T>(&json).unwrap(), value, "{json}");
        json
    }

    #[test]
    fn named_types_are_written_by_field_name() {
        let json = round_trip(Point::new(1.0f32, -2.5, 3.0));
        assert_eq!(json, r#"{"x":1.0,"y":-2.5,"z":3.0}"#);
        let json = round_trip(Rotor::new(0.8f64, 0.0, 0.0, -0.6));
        assert_eq!(json, r#"{"scalar":0.8,"e23":0.0,"e31":0.0,"e12":-0.6}"#);
        round_trip(DualSphere::new(1.0f64, 2.0, 3.0, 4.0));
        round_trip(DualLine::new(1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0));
        round_trip(Motor::new(1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0));
    }

    #[test]
    fn a_multivector_is_its_32_coefficients() {
        let m = Multivector::<f64>::blade("e12").unwrap() + Multivector::blade("e0inf").unwrap();
        let json = round_trip(m);
        assert_eq!(json.matches(',').count(), 31, "{json}");
    }

    #[test]
    fn a_missing_field_is_an_error() {
        assert!(serde_json::from_str::<Point<f32>>(r#"{"x":1.0,"y":2.0}"#).is_err());
    }
}

#[cfg(feature = "mint")]
mod mint_interop {
    use cga_core::{cga, Point, Rotor, Vector};

    #[test]
    fn mint_values_go_through_a_block() {
        let a: Point<f64> = mint::Point3 { x: 0.0, y: 0.0, z: 0.0 }.into();
        let b: Point<f64> = mint::Point3 { x: 3.0, y: 4.0, z: 12.0 }.into();
        let squared: f64 = cga! { let a: Point = a; let b: Point = b; -2.0 * (a << b) };
        assert_eq!(squared, 169.0);
        let v: Vector<f32> = mint::Vector3 { x: 1.0, y: 2.0, z: 3.0 }.into();
        assert_eq!(mint::Vector3::from(v), mint::Vector3 { x: 1.0, y: 2.0, z: 3.0 });
    }

    #[test]
    fn quaternions_map_as_glam_maps_them() {
        let q = glam::Quat::from_rotation_y(0.7);
        let through_mint = Rotor::from(mint::Quaternion { v: mint::Vector3 { x: q.x, y: q.y, z: q.z }, s: q.w });
        assert_eq!(through_mint, Rotor::from(q));
        let back = mint::Quaternion::from(through_mint);
        assert_eq!((back.v.x, back.v.y, back.v.z, back.s), (q.x, q.y, q.z, q.w));
    }
}
