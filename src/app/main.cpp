// easytoy — the plush-toy design window. `easytoy [FILE...]` opens a project, imports meshes and sets a
// reference image, in the order given; with no argument it starts empty.
#include <QApplication>
#include <QCommandLineParser>

#include "app/main_window.h"

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToy");
    QApplication::setApplicationName("EasyToy");
    QApplication::setApplicationVersion(EASYTOY_VERSION);

    QCommandLineParser parser;
    parser.setApplicationDescription("EasyToy: design plush toys and their sewing patterns");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("files", "a project (.etoy), then meshes to import or a reference image", "[files...]");
    parser.process(app);

    easytoy::MainWindow window;
    window.show();
    // Work left by a crash or kill comes first: the user decides before anything else opens.
    window.offer_recovery();
    // A file that cannot be opened is reported in the window, which stays open.
    for (const QString& f : parser.positionalArguments()) window.open_path(f);
    return app.exec();
}
