// The script editor's widget and Lua highlighting (see code_editor.hpp).
#include "code_editor.hpp"

#include <QPainter>
#include <QTextBlock>

namespace sand::gui {

namespace {
class LineNumbers : public QWidget {
 public:
  explicit LineNumbers(CodeEditor* e) : QWidget(e), editor_(e) {}
  QSize sizeHint() const override { return {editor_->lineNumberAreaWidth(), 0}; }

 protected:
  void paintEvent(QPaintEvent* e) override { editor_->paintLineNumbers(e); }

 private:
  CodeEditor* editor_;
};
}  // namespace

CodeEditor::CodeEditor(QWidget* parent) : QPlainTextEdit(parent), numbers_(new LineNumbers(this)) {
  QFont mono(QStringLiteral("monospace"));
  mono.setStyleHint(QFont::Monospace);
  setFont(mono);
  setLineWrapMode(QPlainTextEdit::NoWrap);
  setTabStopDistance(2 * fontMetrics().horizontalAdvance(QLatin1Char(' ')) * 2);
  connect(this, &QPlainTextEdit::blockCountChanged, this, &CodeEditor::updateMargins);
  connect(this, &QPlainTextEdit::updateRequest, this, &CodeEditor::updateArea);
  connect(this, &QPlainTextEdit::textChanged, this, [this] {
    if (error_line_) setErrorLine(0);  // the text the error was about has changed
  });
  updateMargins();
}

int CodeEditor::lineNumberAreaWidth() const {
  int digits = 1;
  for (int n = std::max(1, blockCount()); n >= 10; n /= 10) ++digits;
  return 8 + fontMetrics().horizontalAdvance(QLatin1Char('9')) * std::max(3, digits);
}

void CodeEditor::updateMargins() {
  setViewportMargins(lineNumberAreaWidth(), 0, 0, 0);
}

void CodeEditor::updateArea(const QRect& rect, int dy) {
  if (dy)
    numbers_->scroll(0, dy);
  else
    numbers_->update(0, rect.y(), numbers_->width(), rect.height());
  if (rect.contains(viewport()->rect())) updateMargins();
}

void CodeEditor::resizeEvent(QResizeEvent* e) {
  QPlainTextEdit::resizeEvent(e);
  const QRect cr = contentsRect();
  numbers_->setGeometry(QRect(cr.left(), cr.top(), lineNumberAreaWidth(), cr.height()));
}

void CodeEditor::paintLineNumbers(QPaintEvent* e) {
  QPainter p(numbers_);
  p.fillRect(e->rect(), QColor(240, 240, 236));
  QTextBlock block = firstVisibleBlock();
  int n = block.blockNumber();
  int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
  int bottom = top + qRound(blockBoundingRect(block).height());
  while (block.isValid() && top <= e->rect().bottom()) {
    if (block.isVisible() && bottom >= e->rect().top()) {
      p.setPen(n + 1 == error_line_ ? QColor(176, 0, 32) : QColor(140, 140, 140));
      p.drawText(0, top, numbers_->width() - 4, fontMetrics().height(), Qt::AlignRight,
                 QString::number(n + 1));
    }
    block = block.next();
    top = bottom;
    bottom = top + qRound(blockBoundingRect(block).height());
    ++n;
  }
}

void CodeEditor::setErrorLine(int line) {
  error_line_ = line;
  updateSelections();
  numbers_->update();
  if (line > 0) {
    const QTextBlock b = document()->findBlockByLineNumber(line - 1);
    if (b.isValid()) {
      QTextCursor c(b);
      setTextCursor(c);
      centerCursor();
    }
  }
}

void CodeEditor::updateSelections() {
  QList<QTextEdit::ExtraSelection> sel;
  if (error_line_ > 0) {
    const QTextBlock b = document()->findBlockByLineNumber(error_line_ - 1);
    if (b.isValid()) {
      QTextEdit::ExtraSelection s;
      s.format.setBackground(QColor(255, 205, 210));
      s.format.setProperty(QTextFormat::FullWidthSelection, true);
      s.cursor = QTextCursor(b);
      sel << s;
    }
  }
  setExtraSelections(sel);
}

LuaHighlighter::LuaHighlighter(QTextDocument* doc) : QSyntaxHighlighter(doc) {
  QTextCharFormat keyword, number, api;
  keyword.setForeground(QColor(0, 0, 160));
  keyword.setFontWeight(QFont::Bold);
  number.setForeground(QColor(150, 80, 0));
  api.setForeground(QColor(0, 110, 110));
  string_.setForeground(QColor(160, 20, 20));
  comment_.setForeground(QColor(90, 130, 90));
  comment_.setFontItalic(true);
  rules_.push_back(
      {QRegularExpression(QStringLiteral(
           "\\b(and|break|do|else|elseif|end|false|for|function|goto|if|in|local|nil|not|or|repeat|"
           "return|then|true|until|while)\\b")),
       keyword});
  rules_.push_back({QRegularExpression(QStringLiteral(
                        "\\b(sand|scene|math|string|table|print|require|ipairs|pairs)\\b")),
                    api});
  rules_.push_back(
      {QRegularExpression(QStringLiteral(
           "\\b(0[xX][0-9a-fA-F]+|\\d+\\.?\\d*([eE][-+]?\\d+)?|\\.\\d+([eE][-+]?\\d+)?)\\b")),
       number});
}

void LuaHighlighter::highlightBlock(const QString& text) {
  for (const Rule& r : rules_)
    for (auto it = r.re.globalMatch(text); it.hasNext();) {
      const auto m = it.next();
      setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                r.format);
    }
  // Strings, comments and long brackets, left to right (state 1: inside a long comment,
  // state 2: inside a long string, carried to the next line).
  int i = 0;
  const int n = static_cast<int>(text.size());
  int state = previousBlockState();
  auto close_long = [&](int from, const QTextCharFormat& f, int st) {
    const int end = static_cast<int>(text.indexOf(QStringLiteral("]]"), from));
    if (end < 0) {
      setFormat(from, n - from, f);
      setCurrentBlockState(st);
      return n;
    }
    setFormat(from, end + 2 - from, f);
    return end + 2;
  };
  setCurrentBlockState(0);
  if (state == 1)
    i = close_long(0, comment_, 1);
  else if (state == 2)
    i = close_long(0, string_, 2);
  while (i < n) {
    const QChar c = text[i];
    if (c == QLatin1Char('-') && i + 1 < n && text[i + 1] == QLatin1Char('-')) {
      if (text.mid(i + 2, 2) == QLatin1String("[[")) {
        i = close_long(i, comment_, 1);
        continue;
      }
      setFormat(i, n - i, comment_);
      return;
    }
    if (c == QLatin1Char('[') && i + 1 < n && text[i + 1] == QLatin1Char('[')) {
      i = close_long(i, string_, 2);
      continue;
    }
    if (c == QLatin1Char('"') || c == QLatin1Char('\'')) {
      int j = i + 1;
      while (j < n && text[j] != c) j += text[j] == QLatin1Char('\\') ? 2 : 1;
      setFormat(i, std::min(j + 1, n) - i, string_);
      i = j + 1;
      continue;
    }
    ++i;
  }
}

}  // namespace sand::gui
