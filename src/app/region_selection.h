// src/app/region_selection.h — the region lassoed on an object's surface: what the smoothness
// actions (and later fill painting and local deformation) apply to while it is active.
//
// It remembers the lasso as drawn (view-plane points, the camera, the object, through or not),
// so the faces can be found again after the object's mesh changes (an operation on the region,
// undo), and draws itself over the 3D view: the faces tinted, the lasso dashed. It stays until
// cleared (Esc in the lasso tool, Shift+L) or until its object is gone.
#pragma once
#include <QObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/ops/region.h"

class QPainter;

namespace easytoy {

class Editor;
class Viewport;

class RegionSelection : public QObject {
    Q_OBJECT
public:
    explicit RegionSelection(Editor& editor, QObject* parent = nullptr);

    bool active() const { return !object_.empty(); }
    const std::string& object() const { return object_; }
    const std::vector<Vec2>& stroke() const { return stroke_; }
    const Camera& view() const { return view_; }
    //! The lasso on the view plane of `now` when `now` looks the way the lasso's view did (zoomed
    //! or panned since: the same faces lie under it); nullopt when the view has turned.
    std::optional<std::vector<Vec2>> stroke_in(const Camera& now) const;
    bool through() const { return through_; }
    std::size_t face_count() const { return region_.faces.size(); }

    //! Selects the faces of `object` inside the lasso. On an error (nothing enclosed, a stroke
    //! too small) nothing changes and the message is returned; empty on success.
    QString set(const std::string& object, std::vector<Vec2> stroke, const Camera& view, bool through);
    void clear();

    //! The tinted faces and the lasso, in the viewport's current view.
    void paint(QPainter& p, const Viewport& viewport) const;

signals:
    void changed();

private:
    void refresh();

    Editor& editor_;
    std::string object_;
    std::vector<Vec2> stroke_;
    Camera view_;
    bool through_ = false;
    Region region_;
    MeshPtr mesh_;        //!< the mesh the faces were found on
    Affine transform_;    //!< and its placement then
};

}  // namespace easytoy
