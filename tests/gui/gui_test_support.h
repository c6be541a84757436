// tests/gui/gui_test_support.h — set-up shared by the GUI tests.
#pragma once
#include <QSettings>
#include <QTemporaryDir>

namespace easytoy::gui_test {

//! Sends every QSettings() of the test to `dir`, emptied, so the user's real settings (toolbar
//! layout, recent files) stay out of it. False when the folder could not be made.
inline bool isolate_settings(const QTemporaryDir& dir) {
    if (!dir.isValid()) return false;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QSettings().clear();
    return true;
}

}  // namespace easytoy::gui_test
