// tests/gui/patterns_support.h — the set-up several GUI tests share: a sphere with an outline
// seam in a shown window, its pieces built in the Patterns dock.
#pragma once
#include <QtTest>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"

namespace easytoy::gui_test {

//! Adds a sphere, gives it an outline seam, shows the Patterns dock and waits (up to 20 s) for
//! its pieces. Returns the dock, or nullptr when it or the pieces did not come.
inline PatternPanel* sphere_with_patterns(MainWindow& w) {
    w.action("add_sphere")->trigger();
    w.editor().select("Sphere");
    w.action("seam_outline")->trigger();
    auto* dock = w.findChild<PatternPanel*>("patterns_dock");
    if (!dock) return nullptr;
    if (!dock->isVisible()) w.action("patterns_view")->trigger();
    dock->raise();
    if (!QTest::qWaitFor([&] { return dock->patterns() != nullptr && !dock->busy(); }, 20000)) return nullptr;
    return dock;
}

}  // namespace easytoy::gui_test
