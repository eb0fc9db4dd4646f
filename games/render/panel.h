#pragma once
// A panel in the room for a question the patient answers with a controller: a title, the
// question's text and a row of answer buttons (two for the detection question, a scale's
// points for a short questionnaire). It is laid out once, in its own plane, then drawn and
// hit-tested against pointing rays.
// Panel frame: origin at its centre, +X to the right, +Y up, +Z out of its face (towards
// the reader). Units: metres; frame: world unless a name says local.

#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/draw_list.h"

namespace egoreach::render {

struct PanelContent {
  std::string title;
  std::string text;
  std::vector<std::string> notes;    // after the text, each on its own lines (a scale's anchors)
  std::vector<std::string> answers;  // one button each, left to right
  int selected = -1;                 // the button shown as chosen; -1 for none

  bool operator==(const PanelContent&) const = default;
};

struct PanelPlacement {
  glm::vec3 centre_world_m{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // the panel frame in the world
  float width_m = 0.7f;
};

// A panel `distance_m` ahead of the eye along its view direction flattened onto the floor,
// `drop_m` below the eye, upright and turned to face it. A view straight up or down faces
// the panel along -Z (OpenXR's forward).
PanelPlacement place_panel_before(glm::vec3 eye_world_m, glm::vec3 view_direction_world,
                                  float distance_m = 0.75f, float drop_m = 0.12f);

struct PanelRect {
  glm::vec2 min_local_m{0.0f};
  glm::vec2 max_local_m{0.0f};
  bool contains(glm::vec2 p) const {
    return p.x >= min_local_m.x && p.x <= max_local_m.x && p.y >= min_local_m.y &&
           p.y <= max_local_m.y;
  }
};

struct PanelHit {
  int button = -1;  // the button pointed at; -1 on the panel between buttons
  glm::vec3 point_world_m{0.0f};
  float distance_m = 0.0f;  // along the ray
};

class Panel {
 public:
  // Text sizes: the title's letters 3.2 cm high, the question's 2.4 cm, the buttons' 3.2
  // cm, readable at arm's length in current headsets.
  static constexpr float kTitleCellM = 0.032f;
  static constexpr float kTextCellM = 0.024f;
  static constexpr float kButtonCellM = 0.032f;
  static constexpr float kMarginM = 0.03f;
  static constexpr float kButtonHeightM = 0.08f;

  // Precondition: placement.width_m leaves room for a letter beside the margins.
  Panel(PanelContent content, const PanelPlacement& placement);

  // As drawn: every text through to_font_text.
  const PanelContent& content() const { return content_; }
  const PanelPlacement& placement() const { return placement_; }
  float width_m() const { return placement_.width_m; }
  float height_m() const { return height_m_; }
  // The text's lines, then an empty line and the notes' lines when there are notes.
  const std::vector<std::string>& text_lines() const { return lines_; }
  const std::vector<PanelRect>& buttons() const { return buttons_; }

  glm::vec3 to_world(glm::vec2 local_m) const;
  glm::vec3 normal_world() const;
  // Where a ray (unit direction) meets the front of the panel; empty when it points away
  // from the face, starts behind it, or passes beside the panel.
  std::optional<PanelHit> hit(glm::vec3 origin_world_m, glm::vec3 direction_world) const;

  // The panel, its buttons (`highlighted` in the hover colour, -1 for none; the selected one
  // in the chosen colour) and its text.
  void append(DrawList& out, int highlighted) const;

 private:
  void append_text(DrawList& out, const std::string& line, glm::vec2 start_local_m, float cell_m,
                   float depth_m) const;

  PanelContent content_;
  PanelPlacement placement_;
  std::vector<std::string> lines_;
  std::vector<PanelRect> buttons_;
  float height_m_ = 0.0f;
  float title_top_m_ = 0.0f;  // local y of the top of the title
};

}  // namespace egoreach::render
