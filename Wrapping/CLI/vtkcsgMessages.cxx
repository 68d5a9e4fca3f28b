// SPDX-License-Identifier: BSD-3-Clause
#include "vtkcsgMessages.h"

#include "vtkcsgCommands.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <regex>

#include <unistd.h>

namespace vtkcsg
{
vtkStandardNewMacro(MessageWindow);

namespace
{
// VTK formats a message as "ERROR: In <file>, line <n>\n<Class> (<address>): <text>\n\n";
// only the first line of <text> means something to the user.
std::string FirstLine(const char* text)
{
  std::string message(text ? text : "");
  if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0 ||
    message.rfind("Generic Warning: In ", 0) == 0)
  {
    const size_t newline = message.find('\n');
    message = newline == std::string::npos ? std::string() : message.substr(newline + 1);
  }
  const size_t object = message.find("): ");
  if (object != std::string::npos && message.find(" (0x") < object)
  {
    message = message.substr(object + 3);
  }
  message = message.substr(0, message.find('\n'));
  while (!message.empty() && message.back() == ' ')
  {
    message.pop_back();
  }
  return message;
}
}

MessageWindow* MessageWindow::Install()
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  MessageWindow* window = MessageWindow::New();
  vtkOutputWindow::SetInstance(window);
  window->Delete(); // SetInstance holds the reference
  return window;
}

void MessageWindow::DisplayErrorText(const char* text)
{
  if (!this->FirstError.empty())
  {
    return;
  }
  // The executive's report that an algorithm failed says nothing of why; a reader's
  // warning just before it (e.g. vtkPLYReader's "Could not open PLY file") does.
  static const std::regex failure(R"(^Algorithm (\w+)\(0x[0-9a-fA-F]+\) returned failure)");
  const std::string message = FirstLine(text);
  std::smatch match;
  if (std::regex_search(message, match, failure))
  {
    this->FirstError = this->Warnings.empty() ? match[1].str() + " failed" : this->Warnings.back();
  }
  else
  {
    this->FirstError = message;
  }
}

void MessageWindow::DisplayWarningText(const char* text)
{
  this->Warnings.push_back(FirstLine(text));
}

void MessageWindow::DisplayGenericWarningText(const char* text)
{
  this->DisplayWarningText(text);
}

void MessageWindow::ThrowIfError(const std::string& context)
{
  if (!this->FirstError.empty())
  {
    const std::string message =
      context.empty() ? this->FirstError : context + ": " + this->FirstError;
    this->FirstError.clear();
    this->Warnings.clear();
    throw Error(message);
  }
  for (const std::string& warning : this->Warnings)
  {
    std::cerr << "vtkcsg: warning: " << warning << std::endl;
  }
  this->Warnings.clear();
}

LibraryOutputSilencer::LibraryOutputSilencer()
{
  std::FILE* sink = std::tmpfile();
  std::fflush(stderr);
  this->SavedStandardError = sink ? dup(STDERR_FILENO) : -1;
  if (this->SavedStandardError >= 0)
  {
    dup2(fileno(sink), STDERR_FILENO);
  }
  if (sink)
  {
    std::fclose(sink); // stderr's copy keeps it open until restored
  }
}

LibraryOutputSilencer::~LibraryOutputSilencer()
{
  if (this->SavedStandardError >= 0)
  {
    std::cerr.flush();
    std::fflush(stderr);
    dup2(this->SavedStandardError, STDERR_FILENO);
    close(this->SavedStandardError);
  }
}

CommandLine::CommandLine(std::string command)
  : Command(std::move(command))
{
}

CommandLine& CommandLine::AddFlag(std::initializer_list<std::string> names, Flag set)
{
  this->Entries.push_back({ names, std::move(set), nullptr });
  return *this;
}

CommandLine& CommandLine::AddOption(std::initializer_list<std::string> names, Setter set)
{
  this->Entries.push_back({ names, nullptr, std::move(set) });
  return *this;
}

CommandLine& CommandLine::OnWord(Word take)
{
  this->TakeWord = std::move(take);
  return *this;
}

bool CommandLine::Parse(int argc, char* argv[]) const
{
  const std::string help = " (see vtkcsg " + this->Command + " --help)";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      return false;
    }
    const auto entry =
      std::find_if(this->Entries.begin(), this->Entries.end(), [&](const Entry& e) {
        return std::find(e.Names.begin(), e.Names.end(), arg) != e.Names.end();
      });
    if (entry != this->Entries.end())
    {
      if (entry->SetFlag)
      {
        entry->SetFlag();
      }
      else if (i + 1 < argc)
      {
        entry->SetValue(arg, argv[++i]);
      }
      else
      {
        throw UsageError(arg + " needs a value");
      }
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      throw UsageError("unknown option " + arg + help);
    }
    else if (this->TakeWord)
    {
      this->TakeWord(arg);
    }
    else
    {
      throw UsageError("unknown argument " + arg + help);
    }
  }
  return true;
}

CommandLine::Word CommandLine::One(std::string& slot, const std::string& what)
{
  return [&slot, what](const std::string& word) {
    if (!slot.empty())
    {
      throw UsageError("one " + what + " only, got '" + slot + "' and '" + word + "'");
    }
    slot = word;
  };
}

double FieldValue(vtkDataObject* data, const char* name, int tuple)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && tuple < array->GetNumberOfTuples() && array->GetNumberOfComponents() > 0
    ? array->GetComponent(tuple, 0)
    : 0.0;
}

long long ParseInteger(const std::string& option, const std::string& text, long long minimum)
{
  size_t used = 0;
  long long value = 0;
  try
  {
    value = std::stoll(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < minimum)
  {
    throw UsageError(
      option + " needs an integer of at least " + std::to_string(minimum) + ", not '" + text + "'");
  }
  return value;
}

void ParseImageSize(const std::string& text, int& width, int& height, int minimum)
{
  const size_t x = text.find('x');
  if (x == std::string::npos)
  {
    throw UsageError("--size needs WxH, e.g. 1280x720, not '" + text + "'");
  }
  width = static_cast<int>(ParseInteger("--size width", text.substr(0, x), minimum));
  height = static_cast<int>(ParseInteger("--size height", text.substr(x + 1), minimum));
  if (width > (1 << 15) || height > (1 << 15))
  {
    throw UsageError("--size: at most 32768 pixels a side");
  }
}
}
