// A disabled panel for work that arrives with a later issue.
#include <imgui.h>

#include "app/panels/panel.hpp"

namespace tactus::app {

namespace {

class PlaceholderPanel final : public Panel {
 public:
  PlaceholderPanel(std::string title, std::string note) : title_(std::move(title)), note_(std::move(note)) {}
  const char* title() const override { return title_.c_str(); }
  bool open_by_default() const override { return false; }
  void draw(PanelContext&) override {
    ImGui::BeginDisabled();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(note_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndDisabled();
  }

 private:
  std::string title_, note_;
};

}  // namespace

std::unique_ptr<Panel> make_placeholder_panel(std::string title, std::string note) {
  return std::make_unique<PlaceholderPanel>(std::move(title), std::move(note));
}

}  // namespace tactus::app
