// SceneDocument: loading, saving, selection and change announcements.
#include "scene_document.hpp"

#include <QFileInfo>
#include <QSaveFile>

#include "scene_writer.hpp"
#include "script_runner.hpp"

namespace sand::gui {

dem::Scene default_scene() {
  dem::Scene s;
  dem::Material m;
  m.name = "rock", m.density = 2650, m.kn = 1e6, m.friction = 0.5, m.restitution = 0.5;
  s.add_material(m);
  return s;
}

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), scene_(default_scene()) {
  connect(&stack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

QString SceneDocument::displayName() const {
  return path_.isEmpty() ? tr("untitled.lua") : QFileInfo(path_).fileName();
}

void SceneDocument::reset(dem::Scene scene, const QString& path) {
  scene_ = std::move(scene);
  stack_.clear();
  stack_.setClean();
  path_ = path;
  sel_blocks_.clear(), sel_walls_.clear();
  ++serial_, ++doc_serial_;
  emit pathChanged(path_);
  emit modifiedChanged(false);
  emit loaded();
  emit selectionChanged();
  emit changed();
}

bool SceneDocument::load(const QString& path, QString* error, bool* self_driving) {
  if (self_driving) *self_driving = false;
  sand::lua::ScriptOptions o;
  o.scripts_dir = scripts_dir_.toStdString();
  o.steps_left = [](const dem::Simulation&) -> std::uint64_t { return 0; };  // never step
  o.print = [](const std::string&) {};  // a self-driving script prints when the viewer runs it
  try {
    const sand::lua::ScriptResult r = sand::lua::run_file(path.toStdString(), o);
    if (r.kind != sand::lua::ScriptResult::Kind::Scene || r.ran || r.stopped_at_cap || !r.scene) {
      const bool runs = r.ran || r.stopped_at_cap || r.simulation != nullptr;
      if (self_driving) *self_driving = runs;
      if (error)
        *error =
            runs
                ? tr("%1 runs a simulation itself: it opens in the viewer").arg(path)
                : tr("%1 does not return a scene: end it with `return scene` to edit it").arg(path);
      return false;
    }
    reset(*r.scene, QFileInfo(path).absoluteFilePath());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool SceneDocument::loadBuiltScene(const QString& path, QString* error) {
  sand::lua::ScriptOptions o;
  o.scripts_dir = scripts_dir_.toStdString();
  o.steps_left = [](const dem::Simulation&) -> std::uint64_t { return 0; };
  o.print = [](const std::string&) {};
  try {
    const sand::lua::ScriptResult r = sand::lua::run_file(path.toStdString(), o);
    if (!r.scene) {
      if (error) *error = tr("%1 builds no scene").arg(path);
      return false;
    }
    reset(*r.scene, QString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool SceneDocument::save(const QString& path, QString* error) {
  QSaveFile f(path);
  const std::string text =
      sand::lua::write_scene_lua(scene_, QFileInfo(path).fileName().toStdString());
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) ||
      !f.commit()) {
    if (error) *error = tr("Could not write %1: %2").arg(path, f.errorString());
    return false;
  }
  path_ = QFileInfo(path).absoluteFilePath();
  stack_.setClean();
  emit pathChanged(path_);
  return true;
}

void SceneDocument::markRecovered() {
  stack_.resetClean();  // no state of the stack is what is on disk
  emit modifiedChanged(true);
}

void SceneDocument::setSelection(QSet<int> blocks, QSet<int> walls) {
  if (blocks == sel_blocks_ && walls == sel_walls_) return;
  sel_blocks_ = std::move(blocks), sel_walls_ = std::move(walls);
  emit selectionChanged();
}

void SceneDocument::announce() {
  ++serial_;
  const int nb = static_cast<int>(scene_.blocks.size()), nw = static_cast<int>(scene_.walls.size());
  QSet<int> b, w;
  for (int i : sel_blocks_)
    if (i < nb) b.insert(i);
  for (int i : sel_walls_)
    if (i < nw) w.insert(i);
  setSelection(b, w);  // first: listeners of changed() may read the selected items
  emit changed();
}

}  // namespace sand::gui
