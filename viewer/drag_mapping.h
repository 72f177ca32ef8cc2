// Right-button drag to the edited sphere's material: x moves ksm linearly, y moves ksp on a log
// scale. Pure arithmetic, no window: the viewer feeds it cursor positions in window coordinates.
#pragma once

namespace rc {

struct MaterialValues {
    double ksm = 0;
    double ksp = 1;

    bool operator==(const MaterialValues&) const = default;
};

inline constexpr double kKsmMin = 0.0;
inline constexpr double kKsmMax = 1.0;
// A drag across the whole window width moves ksm by this much.
inline constexpr double kKsmPerWindowWidth = kKsmMax - kKsmMin;
// ksp is kept in [kKspMin, kKspMax] while dragging (widened to hold a start value from the
// command line outside it); a drag across the whole window height spans that factor.
inline constexpr double kKspMin = 1.0;
inline constexpr double kKspMax = 1000.0;
inline constexpr double kKspDecadesPerWindowHeight = 3.0; // log10(kKspMax / kKspMin)

// The values after dragging by (dx, dy) window units from where the button went down, when
// they were `at_press`. y grows downwards (GLFW's cursor), and dragging up raises ksp. An axis
// without movement keeps its value exactly; a window without area changes nothing.
MaterialValues draggedMaterial(MaterialValues at_press, double dx, double dy, int window_width,
                               int window_height);

// One drag at a time, anchored where the button went down, so a press and release without
// movement changes nothing and the values persist after release.
class MaterialDrag {
public:
    explicit MaterialDrag(MaterialValues start) : values_(start), at_press_(start) {}

    void press(double x, double y);
    // Returns true when the values changed. Ignored unless the button is down.
    bool moveTo(double x, double y, int window_width, int window_height);
    void release() { dragging_ = false; }

    bool dragging() const { return dragging_; }
    MaterialValues values() const { return values_; }

private:
    MaterialValues values_;
    MaterialValues at_press_;
    double press_x_ = 0;
    double press_y_ = 0;
    bool dragging_ = false;
};

} // namespace rc
