#include "ThresholdSweep.h"

#include "CommandLine.h"
#include "CsvTable.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "Pipeline.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkRootAnalysis.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace toporootcli
{
namespace
{
// The nodal (level 1) count of a level table (0 when there is no such row).
double nodalCount(vtkTable* levels)
{
  for (vtkIdType r = 0; r < levels->GetNumberOfRows(); ++r)
    if (levels->GetValueByName(r, "level").ToInt() == 1)
      return levels->GetValueByName(r, "count").ToDouble();
  return 0;
}

SweepRow analyse(vtkRootAnalysis* a, const std::string& varied, bool progress)
{
  SweepRow row;
  row.varied = varied;
  const auto start = std::chrono::steady_clock::now();
  try
  {
    runPipeline(a, false);
    vtkImageData* seg = a->GetSegmentation();
    row.s = fieldValue(seg, "ShapeThreshold");
    row.n = fieldValue(seg, "NeighbourhoodThreshold");
    row.k = fieldValue(seg, "KernelThreshold");
    row.b0 = fieldValue(seg, "BettiAfter", 0);
    row.b1 = fieldValue(seg, "BettiAfter", 1);
    row.b2 = fieldValue(seg, "BettiAfter", 2);
    vtkTable* system = a->GetSystemTraits();
    row.point.nodalRoots = nodalCount(a->GetLevelTraits());
    row.point.roots = system->GetValueByName(0, "root_count").ToDouble();
    row.point.totalLength = system->GetValueByName(0, "total_length").ToDouble();
  }
  catch (const std::exception& e)
  {
    row.point.failed = true;
    row.error = e.what();
    row.s = a->GetShapeThreshold();
    row.n = a->GetNeighbourhoodThreshold();
    row.k = a->GetKernelThreshold();
  }
  row.point.threshold = varied == "S" ? row.s : varied == "N" ? row.n : row.k;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress)
    std::cerr << "toporoot analyze: sweep " << varied << " = " << numberText(row.point.threshold) << ": "
              << (row.point.failed ? "failed (" + row.error + ")"
                                   : numberText(row.point.nodalRoots) + " nodal roots, " +
                    numberText(row.point.roots) + " roots, total length " +
                    numberText(std::round(row.point.totalLength * 100) / 100))
              << "\n";
  return row;
}

std::vector<double> valuesOf(const SweepRange& r)
{
  std::vector<double> v;
  const int count = static_cast<int>(std::floor((r.to - r.from) / r.step + 1e-9)) + 1;
  for (int i = 0; i < count; ++i)
    v.push_back(r.from + i * r.step);
  return v;
}
} // namespace

SweepRange parseSweepRange(const std::string& text)
{
  SweepRange r;
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> r.from >> c1 >> r.to >> c2 >> r.step) || c1 != ':' || c2 != ':' || !in.eof() ||
    !std::isfinite(r.from) || !std::isfinite(r.to) || !(r.step > 0) || r.from > r.to ||
    (r.to - r.from) / r.step > 199)
    throw UsageError("--sweep must be from:to:step with from <= to, step > 0 and at most 200 values (e.g. 11:19:1).");
  return r;
}

SweepReport runThresholdSweep(vtkRootAnalysis* a, const SweepRange& range, bool margins, bool progress)
{
  SweepReport report;
  const bool autoS = a->GetAutomaticShapeThreshold();
  const double givenS = a->GetShapeThreshold();
  a->AutomaticShapeThresholdOff();
  for (double s : valuesOf(range))
  {
    a->SetShapeThreshold(s);
    report.rows.push_back(analyse(a, "S", progress));
  }
  std::vector<toporoot::SweepPoint> points;
  for (const SweepRow& r : report.rows)
    points.push_back(r.point);
  report.plateau = toporoot::findPlateau(points);
  if (report.plateau.found)
  {
    report.chosen = true;
    report.chosenS = report.rows[report.plateau.chosen].s;
  }
  if (margins && report.chosen)
  {
    const SweepRow& at = report.rows[report.plateau.chosen];
    const bool autoN = a->GetAutomaticNeighbourhoodThreshold(), autoK = a->GetAutomaticKernelThreshold();
    const double givenN = a->GetNeighbourhoodThreshold(), givenK = a->GetKernelThreshold();
    a->SetShapeThreshold(report.chosenS);
    for (int d = -2; d <= 2; ++d)
    {
      const double n = at.n + d * range.step;
      if (d == 0 || n > report.chosenS)
        continue;
      a->AutomaticNeighbourhoodThresholdOff();
      a->SetNeighbourhoodThreshold(n);
      a->AutomaticKernelThresholdOff();
      a->SetKernelThreshold(at.k);
      report.rows.push_back(analyse(a, "N", progress));
    }
    for (int d = -2; d <= 2; ++d)
    {
      const double k = at.k + d * range.step;
      if (d == 0 || k < report.chosenS)
        continue;
      a->AutomaticNeighbourhoodThresholdOff();
      a->SetNeighbourhoodThreshold(at.n);
      a->AutomaticKernelThresholdOff();
      a->SetKernelThreshold(k);
      report.rows.push_back(analyse(a, "K", progress));
    }
    a->SetAutomaticNeighbourhoodThreshold(autoN);
    a->SetNeighbourhoodThreshold(givenN);
    a->SetAutomaticKernelThreshold(autoK);
    a->SetKernelThreshold(givenK);
  }
  a->SetAutomaticShapeThreshold(autoS);
  a->SetShapeThreshold(givenS);
  return report;
}

void writeSweep(const SweepReport& report, const std::string& folder)
{
  namespace fs = std::filesystem;
  CsvTable t;
  t.header = { "varied", "S", "N", "K", "nodal_roots", "roots", "total_length", "betti0", "betti1", "betti2",
    "in_plateau", "seconds", "error" };
  for (size_t i = 0; i < report.rows.size(); ++i)
  {
    const SweepRow& r = report.rows[i];
    const bool in = r.varied == "S" && report.plateau.found && i >= report.plateau.first && i <= report.plateau.last;
    t.rows.push_back({ r.varied, numberText(r.s), numberText(r.n), numberText(r.k),
      r.point.failed ? "" : numberText(r.point.nodalRoots), r.point.failed ? "" : numberText(r.point.roots),
      r.point.failed ? "" : numberText(r.point.totalLength), numberText(r.b0), numberText(r.b1), numberText(r.b2),
      in ? "1" : "0", numberText(std::round(r.seconds * 100) / 100), r.error });
  }
  t.write((fs::path(folder) / "sweep.csv").string());

  // Three panels against S: nodal roots, roots, total length.
  std::vector<const SweepRow*> rows;
  for (const SweepRow& r : report.rows)
    if (r.varied == "S")
      rows.push_back(&r);
  const double w = 300, h = 170, left = 55, top = 25;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 3 * w + 20 << "\" height=\"" << h + 60
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const char* titles[3] = { "nodal roots", "roots", "total length" };
  const double lo = rows.empty() ? 0 : rows.front()->s, hi = rows.empty() ? 1 : rows.back()->s;
  for (int panel = 0; panel < 3; ++panel)
  {
    auto value = [&](const SweepRow* r) {
      return panel == 0 ? r->point.nodalRoots : panel == 1 ? r->point.roots : r->point.totalLength;
    };
    double vmax = 0;
    for (const SweepRow* r : rows)
      if (!r->point.failed)
        vmax = std::max(vmax, value(r));
    vmax = vmax > 0 ? vmax * 1.1 : 1;
    const double x0 = panel * w + left, pw = w - left - 10, ph = h - 30;
    auto X = [&](double s) { return x0 + (hi > lo ? (s - lo) / (hi - lo) : 0.5) * pw; };
    auto Y = [&](double v) { return top + ph - v / vmax * ph; };
    if (report.plateau.found)
    {
      const double a = X(report.rows[report.plateau.first].s), b = X(report.rows[report.plateau.last].s);
      svg << "<rect x=\"" << a - 3 << "\" y=\"" << top << "\" width=\"" << b - a + 6 << "\" height=\"" << ph
          << "\" fill=\"#dfeedd\"/>\n";
      svg << "<line x1=\"" << X(report.chosenS) << "\" y1=\"" << top << "\" x2=\"" << X(report.chosenS) << "\" y2=\""
          << top + ph << "\" stroke=\"#2a7a2a\" stroke-dasharray=\"4 3\"/>\n";
    }
    svg << "<rect x=\"" << x0 << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
        << "\" fill=\"none\" stroke=\"#444\"/>\n";
    svg << "<text x=\"" << x0 + pw / 2 << "\" y=\"" << top - 8 << "\" text-anchor=\"middle\">" << titles[panel]
        << "</text>\n";
    svg << "<text x=\"" << x0 - 4 << "\" y=\"" << top + 4 << "\" text-anchor=\"end\">" << numberText(vmax / 1.1)
        << "</text>\n<text x=\"" << x0 - 4 << "\" y=\"" << top + ph << "\" text-anchor=\"end\">0</text>\n";
    svg << "<text x=\"" << x0 << "\" y=\"" << top + ph + 15 << "\">" << numberText(lo) << "</text>\n<text x=\""
        << x0 + pw << "\" y=\"" << top + ph + 15 << "\" text-anchor=\"end\">" << numberText(hi) << "</text>\n";
    svg << "<text x=\"" << x0 + pw / 2 << "\" y=\"" << top + ph + 28 << "\" text-anchor=\"middle\">S</text>\n";
    std::string path;
    for (const SweepRow* r : rows)
      if (!r->point.failed)
      {
        path += (path.empty() ? "M" : " L") + numberText(std::round(X(r->s) * 10) / 10) + " " +
          numberText(std::round(Y(value(r)) * 10) / 10);
        svg << "<circle cx=\"" << X(r->s) << "\" cy=\"" << Y(value(r)) << "\" r=\"2.5\" fill=\"#1f5fa8\"/>\n";
      }
    svg << "<path d=\"" << path << "\" fill=\"none\" stroke=\"#1f5fa8\"/>\n";
  }
  svg << "<text x=\"10\" y=\"" << h + 50 << "\">"
      << (report.plateau.found ? "plateau (shaded): nodal roots and total length within 10 % of their medians; "
                                 "dashed: the S chosen"
                               : "no plateau: no three thresholds in a row agree within 10 %")
      << "</text>\n</svg>\n";
  writeTextFile((fs::path(folder) / "sweep.svg").string(), svg.str());
}

JsonObject sweepJson(const SweepReport& report)
{
  JsonObject o;
  std::vector<JsonObject> rows;
  for (const SweepRow& r : report.rows)
  {
    JsonObject j;
    j.text("varied", r.varied).number("S", r.s).number("N", r.n).number("K", r.k);
    if (r.point.failed)
      j.text("error", r.error);
    else
      j.number("nodal_roots", r.point.nodalRoots).number("roots", r.point.roots).number("total_length",
        r.point.totalLength);
    rows.push_back(j);
  }
  o.number("plateau_found", report.plateau.found ? 1 : 0);
  if (report.plateau.found)
    o.number("plateau_from", report.rows[report.plateau.first].s)
      .number("plateau_to", report.rows[report.plateau.last].s)
      .number("chosen_S", report.chosenS)
      .number("nodal_spread", report.plateau.nodalSpread)
      .number("length_spread", report.plateau.lengthSpread);
  o.objects("analyses", rows);
  return o;
}

} // namespace toporootcli
