#include "render/panel.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "render/bitmap_font.h"
#include "render/palette.h"

namespace egoreach::render {
namespace {

constexpr float kGapM = 0.02f;           // between the title, the text and the buttons
constexpr float kButtonGapM = 0.03f;     // between two buttons
constexpr float kThicknessM = 0.01f;     // the panel's board
constexpr float kButtonRaiseM = 0.004f;  // buttons stand out of the board
constexpr float kTextRaiseM = 0.002f;    // letters float just above what they are written on

// A cell's width for a cell height (glyph cells are kCellWidth x kCellHeight pixels).
float cell_width(float cell_height_m) {
  return cell_height_m * static_cast<float>(kCellWidth) / static_cast<float>(kCellHeight);
}

}  // namespace

PanelPlacement place_panel_before(glm::vec3 eye_world_m, glm::vec3 view_direction_world,
                                  float distance_m, float drop_m) {
  glm::vec3 ahead(view_direction_world.x, 0.0f, view_direction_world.z);
  const float length = glm::length(ahead);
  ahead = length > 1e-3f ? ahead / length : glm::vec3(0.0f, 0.0f, -1.0f);
  PanelPlacement p;
  p.centre_world_m = eye_world_m + ahead * distance_m - glm::vec3(0.0f, drop_m, 0.0f);
  // The panel's +Z points back at the eye: a turn about Y taking +Z onto -ahead.
  p.orientation = glm::angleAxis(std::atan2(-ahead.x, -ahead.z), glm::vec3(0.0f, 1.0f, 0.0f));
  return p;
}

Panel::Panel(PanelContent content, const PanelPlacement& placement)
    : content_(std::move(content)), placement_(placement) {
  content_.title = to_font_text(content_.title);
  content_.text = to_font_text(content_.text);
  for (std::string& note : content_.notes)
    note = to_font_text(note);
  for (std::string& answer : content_.answers)
    answer = to_font_text(answer);
  const float inner_m = placement_.width_m - 2.0f * kMarginM;
  assert(inner_m > cell_width(kTitleCellM));
  const int chars = std::max(1, static_cast<int>(inner_m / cell_width(kTextCellM)));
  lines_ = wrap_text(content_.text, chars);
  if (!content_.notes.empty())
    lines_.emplace_back();
  for (const std::string& note : content_.notes) {
    for (std::string& line : wrap_text(note, chars))
      lines_.push_back(std::move(line));
  }
  const float title_h = content_.title.empty() ? 0.0f : kTitleCellM + kGapM;
  const float text_h = static_cast<float>(lines_.size()) * kTextCellM;
  const float buttons_h = content_.answers.empty() ? 0.0f : kGapM + kButtonHeightM;
  height_m_ = 2.0f * kMarginM + title_h + text_h + buttons_h;
  title_top_m_ = 0.5f * height_m_ - kMarginM;
  const std::size_t n = content_.answers.size();
  if (n > 0) {
    const float w = (inner_m - static_cast<float>(n - 1) * kButtonGapM) / static_cast<float>(n);
    const float bottom = -0.5f * height_m_ + kMarginM;
    for (std::size_t i = 0; i < n; ++i) {
      const float left = -0.5f * inner_m + static_cast<float>(i) * (w + kButtonGapM);
      buttons_.push_back({{left, bottom}, {left + w, bottom + kButtonHeightM}});
    }
  }
}

glm::vec3 Panel::to_world(glm::vec2 local_m) const {
  return placement_.centre_world_m + placement_.orientation * glm::vec3(local_m, 0.0f);
}

glm::vec3 Panel::normal_world() const {
  return placement_.orientation * glm::vec3(0.0f, 0.0f, 1.0f);
}

std::optional<PanelHit> Panel::hit(glm::vec3 origin_world_m, glm::vec3 direction_world) const {
  const glm::vec3 n = normal_world();
  const float facing = glm::dot(direction_world, n);
  if (!(facing < -1e-6f))
    return std::nullopt;  // parallel to the panel or pointing away from its face
  const float t = glm::dot(placement_.centre_world_m - origin_world_m, n) / facing;
  if (!(t >= 0.0f))
    return std::nullopt;  // the panel is behind the ray's origin
  const glm::vec3 point = origin_world_m + t * direction_world;
  const glm::vec3 local =
      glm::conjugate(placement_.orientation) * (point - placement_.centre_world_m);
  if (std::abs(local.x) > 0.5f * placement_.width_m || std::abs(local.y) > 0.5f * height_m_)
    return std::nullopt;
  PanelHit h;
  h.point_world_m = point;
  h.distance_m = t;
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    if (buttons_[i].contains({local.x, local.y}))
      h.button = static_cast<int>(i);
  }
  return h;
}

void Panel::append_text(DrawList& out, const std::string& line, glm::vec2 start_local_m,
                        float cell_m, float depth_m) const {
  const glm::vec3 right = placement_.orientation * glm::vec3(cell_width(cell_m), 0.0f, 0.0f);
  const glm::vec3 up = placement_.orientation * glm::vec3(0.0f, cell_m, 0.0f);
  const glm::vec3 lift = normal_world() * depth_m;
  for (std::size_t i = 0; i < line.size(); ++i) {
    GlyphQuad q;
    q.origin_world_m = to_world(start_local_m) + static_cast<float>(i) * right + lift;
    q.right_world_m = right;
    q.up_world_m = up;
    q.colour = palette::kPanelText;
    q.code = printable(line[i]);
    out.glyphs.push_back(q);
  }
}

void Panel::append(DrawList& out, int highlighted) const {
  const glm::vec3 n = normal_world();
  out.add_box(placement_.centre_world_m - n * (0.5f * kThicknessM), placement_.orientation,
              {0.5f * placement_.width_m, 0.5f * height_m_, 0.5f * kThicknessM}, palette::kPanel,
              1.0f);
  const float inner_m = placement_.width_m - 2.0f * kMarginM;
  float y = title_top_m_;
  if (!content_.title.empty()) {
    y -= kTitleCellM;
    append_text(out, content_.title, {-0.5f * inner_m, y}, kTitleCellM, kTextRaiseM);
    y -= kGapM;
  }
  for (const std::string& line : lines_) {
    y -= kTextCellM;
    append_text(out, line, {-0.5f * inner_m, y}, kTextCellM, kTextRaiseM);
  }
  for (std::size_t i = 0; i < buttons_.size(); ++i) {
    const PanelRect& r = buttons_[i];
    const glm::vec2 centre = 0.5f * (r.min_local_m + r.max_local_m);
    const glm::vec2 half = 0.5f * (r.max_local_m - r.min_local_m);
    out.add_box(to_world(centre) + n * (0.5f * kButtonRaiseM), placement_.orientation,
                {half.x, half.y, 0.5f * kButtonRaiseM},
                static_cast<int>(i) == highlighted         ? palette::kButtonHover
                : static_cast<int>(i) == content_.selected ? palette::kButtonChosen
                                                           : palette::kButton,
                1.0f);
    const std::string& label = content_.answers[i];
    const float label_w = static_cast<float>(label.size()) * cell_width(kButtonCellM);
    append_text(out, label, {centre.x - 0.5f * label_w, centre.y - 0.5f * kButtonCellM},
                kButtonCellM, kButtonRaiseM + kTextRaiseM);
  }
}

}  // namespace egoreach::render
