//! Yielding structures: story shear springs with hysteresis in parallel with the
//! linear frame of a shear building (bilinear with kinematic hardening, Bouc-Wen),
//! optional P-Delta, the event location that keeps RK4 accurate across the bilinear
//! kinks, and the open-loop response to a record and prescribed forces.

pub mod bilinear;
pub mod bouc_wen_story;
pub mod drive;
pub mod events;
pub mod respond;
pub mod stories;
pub mod story;

pub use bilinear::Bilinear;
pub use bouc_wen_story::BoucWenStory;
pub use drive::drive;
pub use events::{EventStepper, Layout};
pub use respond::{respond, Response};
pub use stories::Stories;
pub use story::StoryModel;
