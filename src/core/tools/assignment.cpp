// SPDX-License-Identifier: MIT
#include "tools/assignment.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace samba {

std::vector<int> linearAssignment(const std::vector<double>& cost, int n) {
  const double infinity = std::numeric_limits<double>::infinity();
  // Duals u (rows) and v (columns): cost[i][j] - u[i] - v[j] >= 0 throughout. Starting v at each
  // column's least cost (u = 0) keeps that and makes the first paths short.
  std::vector<double> u(n, 0), v(n, infinity);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) v[j] = std::min(v[j], cost[size_t(i) * n + j]);
  std::vector<int> columnOfRow(n, -1), rowOfColumn(n, -1), previousRow(n, -1), unvisited(n);
  std::vector<double> distance(n);
  std::vector<char> rowVisited(n), columnVisited(n);

  for (int newRow = 0; newRow < n; ++newRow) {
    // Dijkstra from newRow over the reduced costs to the nearest unassigned column.
    std::fill(distance.begin(), distance.end(), infinity);
    std::fill(rowVisited.begin(), rowVisited.end(), 0);
    std::fill(columnVisited.begin(), columnVisited.end(), 0);
    std::iota(unvisited.begin(), unvisited.end(), 0);
    int remaining = n, sink = -1, row = newRow;
    double reached = 0;
    while (sink < 0) {
      rowVisited[row] = 1;
      const double* costs = &cost[size_t(row) * n];
      int nearest = -1;
      double lowest = infinity;
      for (int k = 0; k < remaining; ++k) {
        const int j = unvisited[k];
        const double through = reached + costs[j] - u[row] - v[j];
        if (through < distance[j]) {
          distance[j] = through;
          previousRow[j] = row;
        }
        // Among equals, prefer a free column (ends the path), then the first found.
        if (distance[j] < lowest || (distance[j] == lowest && rowOfColumn[j] < 0 &&
                                     (nearest < 0 || rowOfColumn[unvisited[nearest]] >= 0))) {
          lowest = distance[j];
          nearest = k;
        }
      }
      reached = lowest;
      const int column = unvisited[nearest];
      columnVisited[column] = 1;
      unvisited[nearest] = unvisited[--remaining];
      if (rowOfColumn[column] < 0)
        sink = column;
      else
        row = rowOfColumn[column];
    }
    // Update the duals so that the path's reduced costs become 0, then flip the path.
    u[newRow] += reached;
    for (int i = 0; i < n; ++i)
      if (rowVisited[i] && i != newRow) u[i] += reached - distance[columnOfRow[i]];
    for (int j = 0; j < n; ++j)
      if (columnVisited[j]) v[j] -= reached - distance[j];
    for (int column = sink;;) {
      const int i = previousRow[column];
      rowOfColumn[column] = i;
      std::swap(columnOfRow[i], column);
      if (i == newRow) break;
    }
  }
  return columnOfRow;
}

namespace {

// The held formations in time order: start, the key formations (increasing t), end; C is
// Choreography or const Choreography.
template <class C>
std::vector<decltype(&std::declval<C&>().start)> heldFormations(C& c) {
  std::vector<decltype(&c.start)> held{&c.start};
  for (auto& f : c.formations) held.push_back(&f.at);
  held.push_back(&c.end);
  return held;
}

std::string sizeError(const Choreography& c) {
  const size_t n = c.start.size();
  auto mismatch = [&](const std::string& field, size_t size) {
    return field + " has " + std::to_string(size) + " points, start has " + std::to_string(n);
  };
  if (c.end.size() != n) return mismatch("end", c.end.size());
  for (size_t k = 0; k < c.formations.size(); ++k)
    if (c.formations[k].at.size() != n)
      return mismatch("formations[" + std::to_string(k) + "].at", c.formations[k].at.size());
  return "";
}

// Whether the segments pq and rs cross at a point inside both.
bool cross(const Point& p, const Point& q, const Point& r, const Point& s) {
  auto side = [](const Point& a, const Point& b, const Point& c) {
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    return (det > 0) - (det < 0);
  };
  return side(p, q, r) * side(p, q, s) < 0 && side(r, s, p) * side(r, s, q) < 0;
}

// Among places of equal squared travel, those whose straight paths do not cross: two dancers whose
// paths cross swap places when that leaves their squared travel the same (to a relative 1e-12).
// A line to the circle above it has such ties (two places of a circle straight above one another
// are equally far, squared, from two places of a line), and the assignment alone may take the
// crossing one. Each swap shortens the total (unsquared) length, so the rounds end.
void uncrossTies(const Formation& from, Formation& to, const std::vector<int>& free) {
  for (bool swapped = true; swapped;) {
    swapped = false;
    for (size_t a = 0; a < free.size(); ++a)
      for (size_t b = a + 1; b < free.size(); ++b) {
        const int i = free[a], j = free[b];
        if (!cross(from[i], to[i], from[j], to[j])) continue;
        const double kept = (from[i] - to[i]).squaredNorm() + (from[j] - to[j]).squaredNorm();
        const double exchanged = (from[i] - to[j]).squaredNorm() + (from[j] - to[i]).squaredNorm();
        if (exchanged <= kept * (1 + 1e-12)) {
          std::swap(to[i], to[j]);
          swapped = true;
        }
      }
  }
}

}  // namespace

AssignedChoreography assignEndPlaces(const Choreography& choreography, const std::vector<int>& kept) {
  AssignedChoreography out{choreography, sizeError(choreography)};
  if (!out.error.empty()) return out;
  const int n = static_cast<int>(choreography.start.size());
  std::vector<char> isKept(n, 0);
  for (size_t k = 0; k < kept.size(); ++k) {
    if (kept[k] < 0 || kept[k] >= n) {
      out.error = "keep[" + std::to_string(k) + "]: no dancer " + std::to_string(kept[k]) +
                  " (dancers are 0.." + std::to_string(n - 1) + ")";
      return out;
    }
    isKept[kept[k]] = 1;
  }
  for (const Pin& pin : choreography.pins)
    if (pin.dancer >= 0 && pin.dancer < n) isKept[pin.dancer] = 1;
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!isKept[i]) free.push_back(i);
  const int m = static_cast<int>(free.size());
  if (m > kMaxAssignedDancers) {
    out.error = "start: at most " + std::to_string(kMaxAssignedDancers) + " dancers can be assigned places (" +
                std::to_string(m) + " would move; keep some)";
    return out;
  }

  std::vector<Formation*> held = heldFormations(out.value);
  std::vector<double> cost(size_t(m) * m);
  for (size_t k = 0; k + 1 < held.size(); ++k) {
    const Formation& from = *held[k];
    Formation& to = *held[k + 1];
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) cost[size_t(a) * m + b] = (from[free[a]] - to[free[b]]).squaredNorm();
    const std::vector<int> place = linearAssignment(cost, m);
    const Formation places = to;
    for (int a = 0; a < m; ++a) to[free[a]] = places[free[place[a]]];
    uncrossTies(from, to, free);
  }
  return out;
}

double totalSquaredTravel(const Choreography& choreography) {
  const std::vector<const Formation*> held = heldFormations(choreography);
  double total = 0;
  for (size_t k = 0; k + 1 < held.size(); ++k)
    for (size_t i = 0; i < held[k]->size() && i < held[k + 1]->size(); ++i)
      total += ((*held[k])[i] - (*held[k + 1])[i]).squaredNorm();
  return total;
}

}  // namespace samba
