// Debian's hello_xr (package libopenxr-utils) on the simulated runtime, with the Khronos core
// validation layer: it renders with its own OpenGL 4.5 context under Xvfb until the runtime
// ends the session after EGOREACH_SIMXR_FRAMES frames, and exits 0 through the normal session
// states, with no validation message. Its standard input stays open (it quits at end of
// file), and the frames it submitted are dumped: hello_xr clears to its slate colour. The
// same with the runtime's trackers and hand tracking offered and an sRGB format listed first:
// hello_xr enables neither extension and picks a linear format it accepts.
#include <QtTest>

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

namespace {

constexpr const char* kHelloXr = "/usr/bin/hello_xr";

}  // namespace

class TestSimxrHelloXr : public QObject {
  Q_OBJECT

 private slots:
  void runs_until_the_runtime_ends_the_session_data() {
    QTest::addColumn<QStringList>("settings");  // NAME=VALUE
    QTest::newRow("defaults") << QStringList{};
    QTest::newRow("devices and sRGB offered") << QStringList{
        "EGOREACH_SIMXR_TRACKERS=left_elbow,right_elbow,chest,waist",
        "EGOREACH_SIMXR_HAND_TRACKING=1",
        "EGOREACH_SIMXR_SWAPCHAIN_FORMATS=GL_SRGB8_ALPHA8,GL_RGBA8,GL_DEPTH_COMPONENT24"};
  }

  void runs_until_the_runtime_ends_the_session() {
    QFETCH(QStringList, settings);
    if (!QFile::exists(kHelloXr))
      QSKIP("hello_xr is not installed (package libopenxr-utils)");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString validation = dir.filePath("validation.txt");
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XR_RUNTIME_JSON", EGOREACH_SIMXR_MANIFEST);
    env.insert("XR_ENABLE_API_LAYERS", "XR_APILAYER_LUNARG_core_validation");
    env.insert("XR_CORE_VALIDATION_FILE_NAME", validation);
    env.insert("XR_LOADER_DEBUG", "info");  // shows that the layer was loaded
    env.insert("LD_PRELOAD", EGOREACH_VIDMODE_SHIM);
    env.insert("EGOREACH_SIMXR_FRAMES", "45");
    env.insert("EGOREACH_SIMXR_DUMP", dir.path());
    env.insert("EGOREACH_SIMXR_DUMP_EVERY", "15");
    env.insert("EGOREACH_SIMXR_EYE_SIZE", "320x360");
    for (const QString& setting : settings)
      env.insert(setting.section('=', 0, 0), setting.section('=', 1));
    QProcess hello;
    hello.setProcessEnvironment(env);
    hello.setProcessChannelMode(QProcess::MergedChannels);
    hello.start(kHelloXr, {"-g", "OpenGL", "-v"});  // standard input: an open pipe
    QVERIFY2(hello.waitForStarted(), qPrintable(hello.errorString()));
    const bool finished = hello.waitForFinished(120'000);
    const QString output = QString::fromLocal8Bit(hello.readAll());
    if (!finished)
      hello.kill();
    QVERIFY2(finished, qPrintable("hello_xr did not end:\n" + output.right(3000)));
    QCOMPARE(hello.exitStatus(), QProcess::NormalExit);
    QVERIFY2(hello.exitCode() == 0, qPrintable(output.right(3000)));

    // Every state a session passes through, in order, ending in EXITING.
    const QStringList states = {"IDLE->XR_SESSION_STATE_READY",
                                "READY->XR_SESSION_STATE_SYNCHRONIZED",
                                "SYNCHRONIZED->XR_SESSION_STATE_VISIBLE",
                                "VISIBLE->XR_SESSION_STATE_FOCUSED",
                                "FOCUSED->XR_SESSION_STATE_VISIBLE",
                                "VISIBLE->XR_SESSION_STATE_SYNCHRONIZED",
                                "SYNCHRONIZED->XR_SESSION_STATE_STOPPING",
                                "STOPPING->XR_SESSION_STATE_IDLE",
                                "IDLE->XR_SESSION_STATE_EXITING"};
    qsizetype at = 0;
    for (const QString& state : states) {
      at = output.indexOf(state, at);
      QVERIFY2(at >= 0,
               qPrintable("missing state change " + state + " in:\n" + output.right(3000)));
    }
    QVERIFY2(!output.contains("egoreach-simxr:"), qPrintable(output.right(3000)));

    // The layer was loaded and reported nothing: it creates its file with its first message
    // (test_simxr_client shows that it does).
    QVERIFY2(output.contains("succeeded loading layer XR_APILAYER_LUNARG_core_validation"),
             qPrintable(output.left(3000)));
    QFile log(validation);
    const QString messages =
        log.open(QIODevice::ReadOnly) ? QString::fromLocal8Bit(log.readAll()).trimmed() : QString();
    QVERIFY2(messages.isEmpty(), qPrintable(messages));

    // Frames 15, 30 and 45 were dumped; hello_xr clears both eyes to DarkSlateGray.
    for (const int frame : {15, 30, 45})
      for (const int view : {0, 1}) {
        const QString name =
            QString("frame-%1-view-%2.png").arg(frame, 6, 10, QChar('0')).arg(view);
        QImage image(dir.filePath(name));
        QVERIFY2(!image.isNull(), qPrintable(name));
        QCOMPARE(image.size(), QSize(320, 360));
        const QColor corner = image.pixelColor(2, 2);
        QCOMPARE(corner.red(), 47);  // 0.184313729 * 255
        QCOMPARE(corner.green(), 79);
        QCOMPARE(corner.blue(), 79);
      }
    QVERIFY(!QFile::exists(dir.filePath("frame-000060-view-0.png")));
  }
};

QTEST_GUILESS_MAIN(TestSimxrHelloXr)
#include "test_simxr_hello_xr.moc"
