// The workbench's undo commands: every change to a SceneDocument is one of these.
// Rationale (Tiled): a command holds what it needs to go both ways exactly (the states before,
// never an inverse computed in floating point), changes the document's scene, and announces it.
// ChangeValue<Item> is the one template for plain edits of a material, block, wall or the
// settings; a drag pushes a command per mouse move with the same merge id, and mergeWith folds
// them into one undo step. A script run replaces the scene in one step (ReplaceScene).
#pragma once
#include <QSet>
#include <QUndoCommand>
#include <vector>

#include "model/scene.hpp"
#include "scene_document.hpp"

namespace sand::gui {

// Merge ids of commands that a drag repeats (QUndoCommand::id).
enum MergeId { kNoMerge = -1, kMergeTransform = 1, kMergeBlock = 2, kMergeWall = 3 };

class AddBlock : public QUndoCommand {
 public:
  AddBlock(SceneDocument* doc, dem::BlockSpec b);
  void redo() override;
  void undo() override;

 private:
  SceneDocument* doc_;
  dem::BlockSpec b_;
};

class AddWall : public QUndoCommand {
 public:
  AddWall(SceneDocument* doc, dem::WallSpec w);
  void redo() override;
  void undo() override;

 private:
  SceneDocument* doc_;
  dem::WallSpec w_;
};

class AddMaterial : public QUndoCommand {
 public:
  AddMaterial(SceneDocument* doc, dem::Material m);
  void redo() override;
  void undo() override;

 private:
  SceneDocument* doc_;
  dem::Material m_;
};

// Removes blocks and walls by index (the ids after them shift down, as in the scene).
class RemoveItems : public QUndoCommand {
 public:
  RemoveItems(SceneDocument* doc, const QSet<int>& blocks, const QSet<int>& walls);
  void redo() override;
  void undo() override;

 private:
  SceneDocument* doc_;
  std::vector<std::pair<int, dem::BlockSpec>> blocks_;  // ascending index
  std::vector<std::pair<int, dem::WallSpec>> walls_;
};

// Moves (by `delta`, m) and turns (by `angle`, rad ccw about `pivot`) blocks and walls. The
// result is always computed from the states before, so a merged drag is exact. A drag passes
// `origin`, the scene as it was when the drag began: each move's command carries the total
// transform since then, applied to the original states.
class TransformItems : public QUndoCommand {
 public:
  TransformItems(SceneDocument* doc, const QSet<int>& blocks, const QSet<int>& walls,
                 dem::Vec2 delta, double angle = 0.0, dem::Vec2 pivot = {}, int drag = 0,
                 const dem::Scene* origin = nullptr);
  void redo() override;
  void undo() override;
  int id() const override { return drag_ ? kMergeTransform : kNoMerge; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SceneDocument* doc_;
  std::vector<std::pair<int, dem::BlockSpec>> blocks_;
  std::vector<std::pair<int, dem::WallSpec>> walls_;
  dem::Vec2 delta_, pivot_;
  double angle_ = 0.0;
  int drag_ = 0;  // drag serial: commands of one drag merge
};

dem::BlockSpec transformed(const dem::BlockSpec& b, dem::Vec2 delta, double angle, dem::Vec2 pivot);
dem::WallSpec transformed(const dem::WallSpec& w, dem::Vec2 delta, double angle, dem::Vec2 pivot);

// Plain edits: the item at `index` becomes `value`.
enum class Item { Material, Block, Wall, Settings };
template <Item K>
struct ItemTraits;
template <>
struct ItemTraits<Item::Material> {
  using Value = dem::Material;
  static Value& at(dem::Scene& s, int i) { return s.materials.at(i); }
  static constexpr int merge = kNoMerge;
};
template <>
struct ItemTraits<Item::Block> {
  using Value = dem::BlockSpec;
  static Value& at(dem::Scene& s, int i) { return s.blocks.at(i); }
  static constexpr int merge = kMergeBlock;
};
template <>
struct ItemTraits<Item::Wall> {
  using Value = dem::WallSpec;
  static Value& at(dem::Scene& s, int i) { return s.walls.at(i); }
  static constexpr int merge = kMergeWall;
};
template <>
struct ItemTraits<Item::Settings> {
  using Value = dem::Settings;
  static Value& at(dem::Scene& s, int) { return s.settings; }
  static constexpr int merge = kNoMerge;
};

template <Item K>
class ChangeValue : public QUndoCommand {
 public:
  using Value = typename ItemTraits<K>::Value;
  // `drag` != 0: consecutive commands with the same drag serial and index merge.
  ChangeValue(SceneDocument* doc, int index, Value value, const QString& text, int drag = 0)
      : QUndoCommand(text), doc_(doc), index_(index), after_(std::move(value)), drag_(drag) {
    before_ = ItemTraits<K>::at(doc->mutableScene(), index);
  }
  void redo() override { set(after_); }
  void undo() override { set(before_); }
  int id() const override { return drag_ ? ItemTraits<K>::merge : kNoMerge; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const ChangeValue*>(other);
    if (!o || o->drag_ != drag_ || o->index_ != index_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  void set(const Value& v) {
    ItemTraits<K>::at(doc_->mutableScene(), index_) = v;
    doc_->announce();
  }
  SceneDocument* doc_;
  int index_;
  Value before_, after_;
  int drag_;
};

using ChangeMaterial = ChangeValue<Item::Material>;
using ChangeBlock = ChangeValue<Item::Block>;
using ChangeWall = ChangeValue<Item::Wall>;
using ChangeSettings = ChangeValue<Item::Settings>;

// The whole scene replaced (one script run = one undo step).
class ReplaceScene : public QUndoCommand {
 public:
  ReplaceScene(SceneDocument* doc, dem::Scene after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  SceneDocument* doc_;
  dem::Scene before_, after_;
};

// A new drag serial (tools take one per mouse press).
int next_drag_serial();

}  // namespace sand::gui
