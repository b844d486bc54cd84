// Example: Betti numbers of a thresholded image, as a plain VTK pipeline.
//   toporoot-example-betti <image or slice directory> <threshold>
#include "vtkBettiNumbers.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: " << argv[0] << " <image or slice directory> <threshold>\n";
    return 2;
  }
  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(argv[1]);

  vtkNew<vtkBettiNumbers> betti;
  betti->SetInputConnection(reader->GetOutputPort());
  betti->SetThreshold(std::atof(argv[2]));
  betti->SetConnectivity(26);
  betti->Update();

  vtkTable* table = betti->GetOutput();
  if (table->GetNumberOfRows() != 1)
    return 1; // the filters have reported the reason
  for (const char* column : { "Beta0", "Beta1", "Beta2", "EulerCharacteristic" })
    std::cout << column << " = " << table->GetValueByName(0, column).ToString() << "\n";
  return 0;
}
