// Autosave and crash recovery: a child `sand` (offscreen) opens a scene and gets an edit (a
// generation script run through the Script dock, one undo step); once its autosave holds the
// edit it is killed with SIGKILL; the next start offers the autosave and recovers the identical
// scene (field by field), as unsaved work under the scene's own path. A clean close and a save
// leave no autosave behind; an autosave write is atomic.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "autosave.hpp"
#include "commands.hpp"
#include "editor_window.hpp"
#include "main_window.hpp"
#include "model/scene_compare.hpp"
#include "scene_document.hpp"
#include "script_runner.hpp"

using namespace sand::gui;

namespace {
void write(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}
QByteArray read(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("SAND-test"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
  }

  void a_killed_session_is_recovered_identically() {
    const QString autosave = dir_.filePath(QStringLiteral("autosave"));
    const QString scene = dir_.filePath(QStringLiteral("scene.lua"));
    const QString gen = dir_.filePath(QStringLiteral("gen.lua"));
    write(scene,
          "local scene = sand.scene { gravity = {0, -9.81} }\n"
          "scene:material { name = 'rock', density = 2650, kn = 1e6, friction = 0.4 }\n"
          "scene:spline { points = {{-1, 0.2}, {0, -0.1}, {1, 0}}, max_curvature = 0.1 }\n"
          "return scene\n");
    write(gen,
          "sand.generate { scene = scene, region = {-0.5, 0.1, 0.5, 0.4}, radius = {min = 0.008, "
          "max = 0.012},\n"
          "                layout = \"dense\", seed = 3 }\n");
    // The scene the child should have when it is killed.
    sand::lua::ScriptOptions o;
    const sand::lua::ScriptResult r = sand::lua::run_file(scene.toStdString(), o);
    QVERIFY(r.scene);
    dem::Scene expected = *r.scene;
    sand::lua::run_on_scene(read(gen).toStdString(), gen.toStdString(), expected, o);
    QVERIFY(expected.blocks.size() > 100);

    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("SAND_AUTOSAVE_DIR"), autosave);
    env.insert(QStringLiteral("SAND_RECOVER"), QStringLiteral("no"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir_.filePath(QStringLiteral("config")));
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.start(QStringLiteral(SAND_EXE), {scene, QStringLiteral("--script"), gen,
                                           QStringLiteral("--threads"), QStringLiteral("1")});
    QVERIFY(child.waitForStarted(20000));
    const QString file = autosave + QStringLiteral("/autosave-%1.lua").arg(child.processId());
    // The autosave holds the edit (every disc) a moment after it is made.
    QTRY_VERIFY_WITH_TIMEOUT(
        read(file).count("scene:disc") == static_cast<int>(expected.blocks.size()), 30000);
    QVERIFY(QFile::exists(autosave + QStringLiteral("/autosave-%1.lock").arg(child.processId())));
    child.kill();  // SIGKILL: no clean-up of any kind
    QVERIFY(child.waitForFinished(20000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QVERIFY(QFile::exists(file));

    // The next start offers it; accepted, the scene is back, unsaved, under its own path.
    qputenv("SAND_AUTOSAVE_DIR", autosave.toLocal8Bit());
    qputenv("SAND_RECOVER", "yes");
    QCOMPARE(Autosave::orphans().size(), 1);
    MainWindow w;
    w.show();
    SceneDocument* doc = w.editor()->document();
    QTRY_VERIFY_WITH_TIMEOUT(doc->scene().blocks.size() == expected.blocks.size(), 20000);
    QCOMPARE(dem::scene_difference(doc->scene(), expected), std::string());
    QVERIFY(doc->isModified());
    QCOMPARE(doc->path(), QFileInfo(scene).absoluteFilePath());
    QVERIFY(!QFile::exists(file));  // taken over by this session
    QVERIFY(Autosave::orphans().isEmpty());

    // Saving removes this session's autosave; a clean close leaves nothing.
    QVERIFY(QFile::exists(w.editor()->autosave()->file()));
    QVERIFY(w.editor()->saveAs(dir_.filePath(QStringLiteral("recovered.lua"))));
    QVERIFY(!QFile::exists(w.editor()->autosave()->file()));
    doc->undoStack()->push(new RemoveItems(doc, {0}, {}));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(w.editor()->autosave()->file()), 10000);
    qputenv("SAND_UNSAVED", "discard");
    QVERIFY(w.close());
    QVERIFY(!QFile::exists(w.editor()->autosave()->file()));
    QVERIFY(Autosave::orphans().isEmpty());
    qunsetenv("SAND_RECOVER");
    qunsetenv("SAND_UNSAVED");
  }

  void declining_the_recovery_removes_the_autosave() {
    const QString autosave = dir_.filePath(QStringLiteral("autosave2"));
    QDir().mkpath(autosave);
    // An autosave left by a session that is gone (pid 999999999 is not running).
    write(autosave + QStringLiteral("/autosave-999999999.lua"),
          "-- sand autosave of: \nlocal scene = sand.scene {}\nscene:material { name = 'm', "
          "density = 1, kn = 1 }\nreturn scene\n");
    qputenv("SAND_AUTOSAVE_DIR", autosave.toLocal8Bit());
    QCOMPARE(Autosave::orphans().size(), 1);
    qputenv("SAND_RECOVER", "no");
    {
      MainWindow w;
      QTRY_VERIFY_WITH_TIMEOUT(Autosave::orphans().isEmpty(), 10000);
      QVERIFY(!w.editor()->document()->isModified());
    }
    qunsetenv("SAND_RECOVER");
  }
};

QTEST_MAIN(TestAutosave)
#include "test_gui_autosave.moc"
