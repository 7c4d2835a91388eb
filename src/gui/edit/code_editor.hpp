// CodeEditor: a plain-text editor with line numbers and a marked error line; LuaHighlighter:
// Lua syntax colours (keywords, strings, long strings and comments, numbers, the sand API).
#pragma once
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSyntaxHighlighter>

namespace sand::gui {

class CodeEditor : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit CodeEditor(QWidget* parent = nullptr);
  int lineNumberAreaWidth() const;
  void paintLineNumbers(QPaintEvent* e);
  void setErrorLine(int line);  // 1-based; 0 clears
  int errorLine() const { return error_line_; }

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void updateMargins();
  void updateArea(const QRect& rect, int dy);
  void updateSelections();
  QWidget* numbers_;
  int error_line_ = 0;
};

class LuaHighlighter : public QSyntaxHighlighter {
  Q_OBJECT
 public:
  explicit LuaHighlighter(QTextDocument* doc);

 protected:
  void highlightBlock(const QString& text) override;

 private:
  struct Rule {
    QRegularExpression re;
    QTextCharFormat format;
  };
  std::vector<Rule> rules_;
  QTextCharFormat string_, comment_;
};

}  // namespace sand::gui
