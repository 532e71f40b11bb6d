<?xml version="1.0" encoding="utf-8"?>
<VolumeProperties>
  <VolumeProperty name="bone-like" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" scalarOpacity="8 -1000 0 100 0 700 0.7 3000 0.7" gradientOpacity="4 0 1 255 1" colorTransfer="12 -1000 0 0 0 100 0.7 0.25 0.3 3000 1 1 1"/>
  <VolumeProperty name="flat" shade="0" scalarOpacity="4 0 0 255 1" colorTransfer="4 0 1 1 1"/>
</VolumeProperties>
