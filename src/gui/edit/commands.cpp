// The undo commands (see commands.hpp).
#include "commands.hpp"

#include <algorithm>
#include <cmath>

#include "model/polygon_spec.hpp"

namespace sand::gui {

int next_drag_serial() {
  static int serial = 0;
  return ++serial;
}

AddBlock::AddBlock(SceneDocument* doc, dem::BlockSpec b)
    : QUndoCommand(b.kind == dem::BlockKind::Disc ? QObject::tr("Add disc")
                                                  : QObject::tr("Add polygon")),
      doc_(doc),
      b_(std::move(b)) {}

void AddBlock::redo() {
  doc_->mutableScene().blocks.push_back(b_);
  doc_->announce();
  doc_->setSelection({static_cast<int>(doc_->scene().blocks.size()) - 1}, {});
}

void AddBlock::undo() {
  doc_->mutableScene().blocks.pop_back();
  doc_->announce();
}

AddWall::AddWall(SceneDocument* doc, dem::WallSpec w)
    : QUndoCommand(QObject::tr("Add wall")), doc_(doc), w_(std::move(w)) {}

void AddWall::redo() {
  doc_->mutableScene().walls.push_back(w_);
  doc_->announce();
  doc_->setSelection({}, {static_cast<int>(doc_->scene().walls.size()) - 1});
}

void AddWall::undo() {
  doc_->mutableScene().walls.pop_back();
  doc_->announce();
}

AddMaterial::AddMaterial(SceneDocument* doc, dem::Material m)
    : QUndoCommand(QObject::tr("Add material")), doc_(doc), m_(std::move(m)) {}

void AddMaterial::redo() {
  doc_->mutableScene().materials.push_back(m_);
  doc_->announce();
}

void AddMaterial::undo() {
  doc_->mutableScene().materials.pop_back();
  doc_->announce();
}

namespace {
template <class T>
std::vector<std::pair<int, T>> pick(const std::vector<T>& all, const QSet<int>& which) {
  std::vector<int> idx(which.begin(), which.end());
  std::sort(idx.begin(), idx.end());
  std::vector<std::pair<int, T>> out;
  for (int i : idx)
    if (i >= 0 && i < static_cast<int>(all.size())) out.emplace_back(i, all[i]);
  return out;
}
}  // namespace

RemoveItems::RemoveItems(SceneDocument* doc, const QSet<int>& blocks, const QSet<int>& walls)
    : QUndoCommand(QObject::tr("Delete")), doc_(doc) {
  blocks_ = pick(doc->scene().blocks, blocks);
  walls_ = pick(doc->scene().walls, walls);
  setText(QObject::tr("Delete %1 blocks, %2 walls").arg(blocks_.size()).arg(walls_.size()));
}

void RemoveItems::redo() {
  dem::Scene& s = doc_->mutableScene();
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it)
    s.blocks.erase(s.blocks.begin() + it->first);
  for (auto it = walls_.rbegin(); it != walls_.rend(); ++it)
    s.walls.erase(s.walls.begin() + it->first);
  doc_->clearSelection();
  doc_->announce();
}

void RemoveItems::undo() {
  dem::Scene& s = doc_->mutableScene();
  QSet<int> b, w;
  for (const auto& [i, spec] : blocks_) s.blocks.insert(s.blocks.begin() + i, spec), b.insert(i);
  for (const auto& [i, spec] : walls_) s.walls.insert(s.walls.begin() + i, spec), w.insert(i);
  doc_->announce();
  doc_->setSelection(b, w);
}

dem::BlockSpec transformed(const dem::BlockSpec& b, dem::Vec2 delta, double angle,
                           dem::Vec2 pivot) {
  dem::BlockSpec out = b;
  if (b.kind == dem::BlockKind::Disc) {
    out.position =
        (angle != 0.0 ? dem::rotated({b.position}, pivot, angle)[0] : b.position) + delta;
    return out;
  }
  out.vertices = angle != 0.0 ? dem::rotated(b.vertices, pivot, angle) : b.vertices;
  for (dem::Vec2& v : out.vertices) v += delta;
  out.angle = b.angle + angle;
  if (!dem::set_polygon_geometry(out).empty()) return b;  // cannot happen for a rigid motion
  return out;
}

dem::WallSpec transformed(const dem::WallSpec& w, dem::Vec2 delta, double angle, dem::Vec2 pivot) {
  dem::WallSpec out = w;
  if (angle != 0.0) out.points = dem::rotated(w.points, pivot, angle);
  for (dem::Vec2& p : out.points) p += delta;
  if (w.kind == dem::WallKind::Arc) {
    out.center = (angle != 0.0 ? dem::rotated({w.center}, pivot, angle)[0] : w.center) + delta;
    const double deg = angle * 180.0 / M_PI;
    out.from_deg = w.from_deg + deg, out.to_deg = w.to_deg + deg;
  }
  if (w.kind == dem::WallKind::Spline && !w.boundary.natural && angle != 0.0) {
    const double deg = angle * 180.0 / M_PI;
    out.boundary.start_angle_deg += deg, out.boundary.end_angle_deg += deg;
  }
  return out;
}

TransformItems::TransformItems(SceneDocument* doc, const QSet<int>& blocks, const QSet<int>& walls,
                               dem::Vec2 delta, double angle, dem::Vec2 pivot, int drag,
                               const dem::Scene* origin)
    : QUndoCommand(angle != 0.0 ? QObject::tr("Rotate") : QObject::tr("Move")),
      doc_(doc),
      delta_(delta),
      pivot_(pivot),
      angle_(angle),
      drag_(drag) {
  const dem::Scene& from = origin ? *origin : doc->scene();
  blocks_ = pick(from.blocks, blocks);
  walls_ = pick(from.walls, walls);
}

void TransformItems::redo() {
  dem::Scene& s = doc_->mutableScene();
  for (const auto& [i, b] : blocks_) s.blocks[i] = transformed(b, delta_, angle_, pivot_);
  for (const auto& [i, w] : walls_) s.walls[i] = transformed(w, delta_, angle_, pivot_);
  doc_->announce();
}

void TransformItems::undo() {
  dem::Scene& s = doc_->mutableScene();
  for (const auto& [i, b] : blocks_) s.blocks[i] = b;
  for (const auto& [i, w] : walls_) s.walls[i] = w;
  doc_->announce();
}

bool TransformItems::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const TransformItems*>(other);
  if (!o || o->drag_ != drag_ || o->blocks_.size() != blocks_.size() ||
      o->walls_.size() != walls_.size())
    return false;
  delta_ = o->delta_, angle_ = o->angle_, pivot_ = o->pivot_;  // totals since the drag began
  return true;
}

ReplaceScene::ReplaceScene(SceneDocument* doc, dem::Scene after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->scene()), after_(std::move(after)) {}

void ReplaceScene::redo() {
  doc_->mutableScene() = after_;
  doc_->announce();
}

void ReplaceScene::undo() {
  doc_->mutableScene() = before_;
  doc_->announce();
}

}  // namespace sand::gui
