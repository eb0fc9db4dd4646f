#pragma once
// The colours of the scene (sRGB, 0..1), chosen so that each thing a patient must tell
// apart reads at a glance and a test can tell them apart by hue: a warm skin for the hands
// and head, a blue shirt, a yellow active target turning green while it is held, neutral
// greys and browns for the room.

#include <glm/vec4.hpp>

namespace egoreach::render::palette {

inline constexpr glm::vec4 kSkin{0.93f, 0.69f, 0.55f, 1.0f};
inline constexpr glm::vec4 kShirt{0.22f, 0.42f, 0.78f, 1.0f};
inline constexpr glm::vec4 kTrousers{0.25f, 0.27f, 0.33f, 1.0f};
inline constexpr glm::vec4 kShoe{0.12f, 0.12f, 0.13f, 1.0f};

inline constexpr glm::vec4 kTargetActive{1.0f, 0.85f, 0.05f, 1.0f};    // yellow: reach me
inline constexpr glm::vec4 kTargetHeld{0.15f, 0.95f, 0.30f, 1.0f};     // green: dwell running
inline constexpr glm::vec4 kTargetDone{0.25f, 0.55f, 0.30f, 1.0f};     // dim green: done
inline constexpr glm::vec4 kTargetWaiting{0.85f, 0.55f, 0.20f, 1.0f};  // shown, not yet active

inline constexpr glm::vec4 kFloor{0.55f, 0.50f, 0.44f, 1.0f};
inline constexpr glm::vec4 kWall{0.80f, 0.80f, 0.77f, 1.0f};
inline constexpr glm::vec4 kChair{0.45f, 0.30f, 0.18f, 1.0f};
inline constexpr glm::vec4 kClear{0.70f, 0.78f, 0.86f, 1.0f};  // behind everything

inline constexpr glm::vec4 kPanel{0.10f, 0.14f, 0.22f, 1.0f};
inline constexpr glm::vec4 kPanelText{0.96f, 0.96f, 0.96f, 1.0f};
inline constexpr glm::vec4 kButton{0.27f, 0.33f, 0.45f, 1.0f};
inline constexpr glm::vec4 kButtonHover{0.30f, 0.62f, 0.95f, 1.0f};
inline constexpr glm::vec4 kButtonChosen{0.20f, 0.70f, 0.35f, 1.0f};  // an answer not confirmed
inline constexpr glm::vec4 kPointer{0.95f, 0.95f, 1.0f, 1.0f};

}  // namespace egoreach::render::palette
