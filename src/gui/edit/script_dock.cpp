// The script dock (see script_dock.hpp).
#include "script_dock.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QSaveFile>
#include <QSplitter>
#include <QVBoxLayout>

#include "code_editor.hpp"
#include "commands.hpp"
#include "model/scene_compare.hpp"
#include "script_runner.hpp"

namespace sand::gui {

ScriptDock::ScriptDock(SceneDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  auto* bar = new QHBoxLayout;
  name_ = new QLabel(tr("untitled-script.lua"));
  auto* open = new QPushButton(tr("Open..."));
  auto* save = new QPushButton(tr("Save..."));
  run_ = new QPushButton(tr("Run on scene"));
  stop_ = new QPushButton(tr("Stop"));
  run_->setToolTip(
      tr("Run the script with the global `scene` bound to the scene being edited (one undo step)"));
  stop_->setEnabled(false);
  bar->addWidget(name_, 1);
  for (QPushButton* b : {open, save, run_, stop_}) bar->addWidget(b);
  v->addLayout(bar);
  auto* split = new QSplitter(Qt::Vertical);
  editor_ = new CodeEditor;
  new LuaHighlighter(editor_->document());
  console_ = new QPlainTextEdit;
  console_->setReadOnly(true);
  console_->setMaximumBlockCount(5000);
  console_->setFont(editor_->font());
  split->addWidget(editor_);
  split->addWidget(console_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  v->addWidget(split, 1);
  connect(run_, &QPushButton::clicked, this, &ScriptDock::run);
  connect(stop_, &QPushButton::clicked, this, &ScriptDock::stop);
  connect(open, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open a Lua script"), scripts_dir_,
                                                   tr("Lua (*.lua)"));
    if (!p.isEmpty()) openScript(p);
  });
  connect(save, &QPushButton::clicked, this, [this] {
    const QString p =
        QFileDialog::getSaveFileName(this, tr("Save the script"), path_, tr("Lua (*.lua)"));
    if (!p.isEmpty()) saveScript(p);
  });
  setScript(QStringLiteral("-- A generation script: `scene` is the scene being edited.\n"
                           "sand.generate { scene = scene, region = {0, 0, 0.2, 0.1}, radius = "
                           "0.005, layout = \"regular\" }\n"),
            tr("untitled-script.lua"));
}

ScriptDock::~ScriptDock() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

void ScriptDock::setScript(const QString& code, const QString& name) {
  editor_->setPlainText(code);
  path_.clear();
  chunk_ = name;
  name_->setText(name);
}

void ScriptDock::openScript(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return print(tr("cannot open %1").arg(path), true);
  editor_->setPlainText(QString::fromUtf8(f.readAll()));
  path_ = QFileInfo(path).absoluteFilePath();
  chunk_ = path_;
  name_->setText(QFileInfo(path).fileName());
  name_->setToolTip(path_);
}

bool ScriptDock::saveScript(const QString& path) {
  QSaveFile f(path);
  const QByteArray text = editor_->toPlainText().toUtf8();
  if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
    print(tr("cannot write %1").arg(path), true);
    return false;
  }
  path_ = chunk_ = QFileInfo(path).absoluteFilePath();
  name_->setText(QFileInfo(path).fileName());
  return true;
}

void ScriptDock::print(const QString& line, bool error) {
  if (error)
    console_->appendHtml(
        QStringLiteral("<span style='color:#b00020'>%1</span>").arg(line.toHtmlEscaped()));
  else
    console_->appendPlainText(line);
}

void ScriptDock::run() {
  if (running_) return;
  if (thread_.joinable()) thread_.join();
  running_ = true;
  cancel_ = false;
  run_->setEnabled(false);
  stop_->setEnabled(true);
  editor_->setErrorLine(0);
  print(tr("-- running %1").arg(name_->text()));
  emit runningChanged(true);
  auto scene = std::make_shared<dem::Scene>(doc_->scene());
  const std::string code = editor_->toPlainText().toStdString(), chunk = chunk_.toStdString();
  sand::lua::ScriptOptions o;
  o.scripts_dir = scripts_dir_.toStdString();
  o.instruction_limit = instruction_limit_;
  o.memory_limit = 512ull << 20;
  o.cancel = &cancel_;
  QPointer<ScriptDock> self(this);
  o.print = [self](const std::string& s) {
    const QString line = QString::fromStdString(s);
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [self, line] {
          if (self) self->print(line);
        },
        Qt::QueuedConnection);
  };
  thread_ = std::thread([self, scene, code, chunk, o] {
    bool ok = true;
    QString error, file;
    int line = 0;
    try {
      sand::lua::run_on_scene(code, chunk, *scene, o);
    } catch (const sand::lua::ScriptError& e) {
      ok = false, error = QString::fromStdString(e.what()), line = e.line,
      file = QString::fromStdString(e.file);
    } catch (const std::exception& e) {
      ok = false, error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [self, ok, error, line, file, scene] {
          if (self) self->done(ok, error, line, file, scene);
        },
        Qt::QueuedConnection);
  });
}

void ScriptDock::stop() {
  if (running_) cancel_ = true;
}

void ScriptDock::done(bool ok, const QString& error, int line, const QString& file,
                      std::shared_ptr<dem::Scene> result) {
  running_ = false;
  run_->setEnabled(true);
  stop_->setEnabled(false);
  if (ok) {
    const int added =
        static_cast<int>(result->blocks.size()) - static_cast<int>(doc_->scene().blocks.size());
    if (!dem::scene_difference(*result, doc_->scene()).empty()) {
      doc_->undoStack()->push(
          new ReplaceScene(doc_, std::move(*result), tr("Run %1").arg(name_->text())));
      print(tr("-- done: %1 blocks added (one undo step)").arg(added));
    } else {
      print(tr("-- done: the scene is unchanged"));
    }
  } else {
    print(error, true);
    if (line > 0 && (file == chunk_ || QFileInfo(file).fileName() == QFileInfo(chunk_).fileName()))
      editor_->setErrorLine(line);
  }
  emit runningChanged(false);
  emit finished(ok);
}

}  // namespace sand::gui
