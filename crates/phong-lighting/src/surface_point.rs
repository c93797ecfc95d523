//! The geometry at one surface point.

/// Defines `SurfacePoint` for one float type.
macro_rules! surface_point_items {
    ($t:ident, $V:ident) => {
        /// Where the lighting equation is evaluated.
        ///
        /// `normal` is the unit surface normal N, or exactly zero where there is
        /// none (a degenerate face or a vertex with no usable face): then the
        /// diffuse and specular terms are zero and `shade` gives `ke + ka·Ia`.
        /// `to_viewer` is the unit vector V from the point towards the eye.
        /// Neither is normalised by `shade` (the caller has them unit already);
        /// other finite values never give NaN, but the terms are then scaled.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct SurfacePoint {
            /// World-space position (used by point lights).
            pub position: $V,
            /// Unit normal N (or zero), pointing away from the surface.
            pub normal: $V,
            /// Unit direction V from the point towards the viewer.
            pub to_viewer: $V,
        }
    };
}

pub(crate) use surface_point_items;
