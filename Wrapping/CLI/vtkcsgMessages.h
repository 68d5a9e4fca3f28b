// SPDX-License-Identifier: BSD-3-Clause
#ifndef vtkcsgMessages_h
#define vtkcsgMessages_h

#include "vtkOutputWindow.h"

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

class vtkDataObject;

namespace vtkcsg
{
/**
 * Collects VTK's errors and warnings instead of printing them, so that a failing
 * command says why in one line; the warnings of a step that succeeds are printed
 * one line each.
 */
class MessageWindow : public vtkOutputWindow
{
public:
  static MessageWindow* New();
  vtkTypeMacro(MessageWindow, vtkOutputWindow);

  /** Makes a MessageWindow VTK's output window and silences vtkLogger's copy on stderr. */
  static MessageWindow* Install();

  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;

  /** Throws vtkcsg::Error("<context>: <first error>") if an error came since the last call
   * (without "<context>: " when it is empty); otherwise prints the warnings since then. */
  void ThrowIfError(const std::string& context);

protected:
  MessageWindow() = default;
  ~MessageWindow() override = default;

private:
  MessageWindow(const MessageWindow&) = delete;
  void operator=(const MessageWindow&) = delete;

  std::string FirstError;
  std::vector<std::string> Warnings;
};

/**
 * While alive, what C libraries print on stderr themselves (libpng's "libpng error: ..."
 * before OpenCV reports the image unreadable) goes to a temporary file and is dropped:
 * the command's own error, raised after, is then its one line.
 */
class LibraryOutputSilencer
{
public:
  LibraryOutputSilencer();
  ~LibraryOutputSilencer();
  LibraryOutputSilencer(const LibraryOutputSilencer&) = delete;
  void operator=(const LibraryOutputSilencer&) = delete;

private:
  int SavedStandardError = -1;
};

/**
 * A subcommand's command line as a table: each option's names and what it does, and what
 * becomes of the words that are not options, in the order they come. Every subcommand
 * parses through one, so they answer -h, unknown options and missing values alike.
 */
class CommandLine
{
public:
  using Flag = std::function<void()>;
  using Setter = std::function<void(const std::string& option, const std::string& value)>;
  using Word = std::function<void(const std::string& word)>;

  /** `command` is named in the errors: "(see vtkcsg <command> --help)". */
  explicit CommandLine(std::string command);

  CommandLine& AddFlag(std::initializer_list<std::string> names, Flag set);
  CommandLine& AddOption(std::initializer_list<std::string> names, Setter set);
  /** What a word that is not an option goes to; without it, a word is an error. */
  CommandLine& OnWord(Word take);

  /** Runs argv[1] to argv[argc - 1] through the table; false when -h or --help comes (the
   * rest unread). Throws a UsageError for an unknown option, an option without its value,
   * or a word with nowhere to go. */
  bool Parse(int argc, char* argv[]) const;

  /** A word handler taking one word into `slot`; a second is "one <what> only". */
  static Word One(std::string& slot, const std::string& what);

private:
  struct Entry
  {
    std::vector<std::string> Names;
    Flag SetFlag;    // a flag, or ...
    Setter SetValue; // ... an option with a value
  };
  std::string Command;
  std::vector<Entry> Entries;
  Word TakeWord;
};

/** The first component of tuple `tuple` of the field data array `name` of `data` (a filter's
 * figure), or 0 where there is no such array or tuple. */
double FieldValue(vtkDataObject* data, const char* name, int tuple = 0);

/** `text` as an integer of at least `minimum`; throws a UsageError naming `option`. */
long long ParseInteger(const std::string& option, const std::string& text, long long minimum);

/** `--size WxH`; a UsageError unless both are in [minimum, 32768]. */
void ParseImageSize(const std::string& text, int& width, int& height, int minimum = 1);
}

#endif
